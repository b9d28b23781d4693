experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024603850322165492
final_nrmse: 0.21919798982308594
final_rmse_per_effect:
  dx:
    rmse: 0.0195244011742968
    unit: m
  dy:
    rmse: 0.028800983666120973
    unit: m
final: RMSE 24.60 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
