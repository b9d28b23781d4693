experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.021959170819140426
final_nrmse: 0.25862537625686255
final_rmse_per_effect:
  dx:
    rmse: 0.020550954938895135
    unit: m
  dy:
    rmse: 0.02328236708816091
    unit: m
final: RMSE 21.96 mm
evaluations: 30
