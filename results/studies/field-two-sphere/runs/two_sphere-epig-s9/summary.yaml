experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.026057395727474657
final_nrmse: 0.29347817067887144
final_rmse_per_effect:
  dx:
    rmse: 0.022659402572385478
    unit: m
  dy:
    rmse: 0.029060750493732926
    unit: m
final: RMSE 26.06 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
