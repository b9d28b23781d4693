experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023902355804954593
final_nrmse: 0.21231183949705157
final_rmse_per_effect:
  dx:
    rmse: 0.018796621341183373
    unit: m
  dy:
    rmse: 0.02809505743381678
    unit: m
final: RMSE 23.90 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
