experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.024101246611845203
final_nrmse: 0.2818095095640842
final_rmse_per_effect:
  dx:
    rmse: 0.022295560935976202
    unit: m
  dy:
    rmse: 0.025780770722383953
    unit: m
final: RMSE 24.10 mm
evaluations: 30
