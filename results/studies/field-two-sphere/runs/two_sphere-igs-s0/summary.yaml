experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.02062646329660802
final_nrmse: 0.2306635545904539
final_rmse_per_effect:
  dx:
    rmse: 0.01772091049580219
    unit: m
  dy:
    rmse: 0.02317048353946035
    unit: m
final: RMSE 20.63 mm
evaluations: 30
