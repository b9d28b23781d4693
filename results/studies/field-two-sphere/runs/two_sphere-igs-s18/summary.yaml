experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.020057420682188628
final_nrmse: 0.2243867422497255
final_rmse_per_effect:
  dx:
    rmse: 0.01724341362833306
    unit: m
  dy:
    rmse: 0.02252254282461893
    unit: m
final: RMSE 20.06 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
