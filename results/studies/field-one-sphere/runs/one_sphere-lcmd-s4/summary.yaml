experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.02244503682618154
final_nrmse: 0.20435227488816396
final_rmse_per_effect:
  dx:
    rmse: 0.018962876404748363
    unit: m
  dy:
    rmse: 0.025455228828583126
    unit: m
final: RMSE 22.45 mm
evaluations: 30
