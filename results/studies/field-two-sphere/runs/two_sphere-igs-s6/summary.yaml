experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.02059839246801191
final_nrmse: 0.2298340267496314
final_rmse_per_effect:
  dx:
    rmse: 0.017629032697985967
    unit: m
  dy:
    rmse: 0.02319061772928526
    unit: m
final: RMSE 20.60 mm
evaluations: 30
