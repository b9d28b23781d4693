experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.02348263540664853
final_nrmse: 0.2090319887568516
final_rmse_per_effect:
  dx:
    rmse: 0.01858718091641161
    unit: m
  dy:
    rmse: 0.02752062929628879
    unit: m
final: RMSE 23.48 mm
evaluations: 30
