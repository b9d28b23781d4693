experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02403329959573296
final_nrmse: 0.21532525749995696
final_rmse_per_effect:
  dx:
    rmse: 0.0193942377701853
    unit: m
  dy:
    rmse: 0.02791169146128614
    unit: m
final: RMSE 24.03 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
