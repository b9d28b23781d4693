experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.02201606882294188
final_nrmse: 0.1991257287863801
final_rmse_per_effect:
  dx:
    rmse: 0.01825858371620449
    unit: m
  dy:
    rmse: 0.025219807562933093
    unit: m
final: RMSE 22.02 mm
evaluations: 30
