experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.029990911562745068
final_nrmse: 0.32627043396095895
final_rmse_per_effect:
  dx:
    rmse: 0.024557242023792756
    unit: m
  dy:
    rmse: 0.034581084669420926
    unit: m
final: RMSE 29.99 mm
evaluations: 30
