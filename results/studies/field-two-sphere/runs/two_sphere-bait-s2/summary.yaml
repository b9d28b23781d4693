experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.026033748035626185
final_nrmse: 0.2899146192335296
final_rmse_per_effect:
  dx:
    rmse: 0.022206313851470084
    unit: m
  dy:
    rmse: 0.029366506409427572
    unit: m
final: RMSE 26.03 mm
evaluations: 30
