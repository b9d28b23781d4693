experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.027092497590268473
final_nrmse: 0.3254865508753447
final_rmse_per_effect:
  dx:
    rmse: 0.02616328382602703
    unit: m
  dy:
    rmse: 0.027990881207924773
    unit: m
final: RMSE 27.09 mm
evaluations: 30
