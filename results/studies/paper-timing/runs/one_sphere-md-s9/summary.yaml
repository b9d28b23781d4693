experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02436260143886724
final_nrmse: 0.21607965622696265
final_rmse_per_effect:
  dx:
    rmse: 0.019072051958730154
    unit: m
  dy:
    rmse: 0.028693719379363995
    unit: m
final: RMSE 24.36 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
