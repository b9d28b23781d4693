experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023857248239043415
final_nrmse: 0.21267751206576538
final_rmse_per_effect:
  dx:
    rmse: 0.01896704314562676
    unit: m
  dy:
    rmse: 0.027903187298059903
    unit: m
final: RMSE 23.86 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
