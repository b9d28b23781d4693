experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024115568864241845
final_nrmse: 0.21265454074837167
final_rmse_per_effect:
  dx:
    rmse: 0.01854283861436685
    unit: m
  dy:
    rmse: 0.028623145519203995
    unit: m
final: RMSE 24.12 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
