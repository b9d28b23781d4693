experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024735070935306212
final_nrmse: 0.21765701101043802
final_rmse_per_effect:
  dx:
    rmse: 0.018892846949647858
    unit: m
  dy:
    rmse: 0.029439901536629516
    unit: m
final: RMSE 24.74 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
