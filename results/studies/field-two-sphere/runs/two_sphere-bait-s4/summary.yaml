experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.025764408358821544
final_nrmse: 0.278154081298733
final_rmse_per_effect:
  dx:
    rmse: 0.020809281403626794
    unit: m
  dy:
    rmse: 0.02990958514631886
    unit: m
final: RMSE 25.76 mm
evaluations: 30
