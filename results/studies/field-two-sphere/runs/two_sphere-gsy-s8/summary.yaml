experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.02552039454661393
final_nrmse: 0.3025539080292302
final_rmse_per_effect:
  dx:
    rmse: 0.024135447290054467
    unit: m
  dy:
    rmse: 0.026833957213550995
    unit: m
final: RMSE 25.52 mm
evaluations: 30
