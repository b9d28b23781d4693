experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.022407630241862164
final_nrmse: 0.19960545075427666
final_rmse_per_effect:
  dx:
    rmse: 0.01777456334303161
    unit: m
  dy:
    rmse: 0.02623487533945202
    unit: m
final: RMSE 22.41 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
