experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.021562932767434952
final_nrmse: 0.23413877459047194
final_rmse_per_effect:
  dx:
    rmse: 0.017596682746488315
    unit: m
  dy:
    rmse: 0.024905358768451437
    unit: m
final: RMSE 21.56 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
