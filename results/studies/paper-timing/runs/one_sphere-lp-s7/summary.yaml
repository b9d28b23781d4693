experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024297519600237235
final_nrmse: 0.22047183886813673
final_rmse_per_effect:
  dx:
    rmse: 0.02033533128730319
    unit: m
  dy:
    rmse: 0.02769861402459434
    unit: m
final: RMSE 24.30 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
