experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.023872457527598378
final_nrmse: 0.21162539945863357
final_rmse_per_effect:
  dx:
    rmse: 0.018659386479300148
    unit: m
  dy:
    rmse: 0.02813566691994501
    unit: m
final: RMSE 23.87 mm
evaluations: 30
