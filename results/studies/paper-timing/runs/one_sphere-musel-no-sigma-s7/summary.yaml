experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.022621864723302205
final_nrmse: 0.20667953226159005
final_rmse_per_effect:
  dx:
    rmse: 0.019296253540559485
    unit: m
  dy:
    rmse: 0.025517682622393668
    unit: m
final: RMSE 22.62 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
