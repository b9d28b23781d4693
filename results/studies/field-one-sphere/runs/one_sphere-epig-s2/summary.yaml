experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.028839577968252376
final_nrmse: 0.2615142622901452
final_rmse_per_effect:
  dx:
    rmse: 0.02409230289331516
    unit: m
  dy:
    rmse: 0.03290901785332666
    unit: m
final: RMSE 28.84 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
