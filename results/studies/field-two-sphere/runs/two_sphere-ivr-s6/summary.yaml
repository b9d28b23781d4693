experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02490555446416145
final_nrmse: 0.2683313769565542
final_rmse_per_effect:
  dx:
    rmse: 0.020041315515566475
    unit: m
  dy:
    rmse: 0.02896409775463645
    unit: m
final: RMSE 24.91 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
