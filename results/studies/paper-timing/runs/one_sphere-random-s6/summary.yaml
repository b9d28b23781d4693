experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.025611092591465816
final_nrmse: 0.23307918484889042
final_rmse_per_effect:
  dx:
    rmse: 0.021612356057250384
    unit: m
  dy:
    rmse: 0.029064793016842602
    unit: m
final: RMSE 25.61 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
