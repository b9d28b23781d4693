experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.029335232858990517
final_nrmse: 0.26078319121980065
final_rmse_per_effect:
  dx:
    rmse: 0.02312665408338561
    unit: m
  dy:
    rmse: 0.03444226538266343
    unit: m
final: RMSE 29.34 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
