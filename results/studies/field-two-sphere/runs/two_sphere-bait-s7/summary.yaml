experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.024116971576468235
final_nrmse: 0.2633237825340644
final_rmse_per_effect:
  dx:
    rmse: 0.01987545550519567
    unit: m
  dy:
    rmse: 0.027716834316013458
    unit: m
final: RMSE 24.12 mm
evaluations: 30
