experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.020776861575091142
final_nrmse: 0.2365088979968916
final_rmse_per_effect:
  dx:
    rmse: 0.018393469970553418
    unit: m
  dy:
    rmse: 0.022913668764808215
    unit: m
final: RMSE 20.78 mm
evaluations: 30
