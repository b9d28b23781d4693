experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.024534050256818412
final_nrmse: 0.2852426947188545
final_rmse_per_effect:
  dx:
    rmse: 0.02248805134246399
    unit: m
  dy:
    rmse: 0.026422089070073325
    unit: m
final: RMSE 24.53 mm
evaluations: 30
