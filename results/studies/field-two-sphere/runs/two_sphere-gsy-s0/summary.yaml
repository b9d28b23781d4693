experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.027060901171239268
final_nrmse: 0.30722638050635936
final_rmse_per_effect:
  dx:
    rmse: 0.023850762271494377
    unit: m
  dy:
    rmse: 0.029928679948634834
    unit: m
final: RMSE 27.06 mm
evaluations: 30
