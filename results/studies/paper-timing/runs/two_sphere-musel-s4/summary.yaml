experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02071412921210992
final_nrmse: 0.22594593246488381
final_rmse_per_effect:
  dx:
    rmse: 0.017041190497485998
    unit: m
  dy:
    rmse: 0.02382746575824555
    unit: m
final: RMSE 20.71 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
