experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.024325152721876894
final_nrmse: 0.21284010755358226
final_rmse_per_effect:
  dx:
    rmse: 0.018244923967279888
    unit: m
  dy:
    rmse: 0.029164170814776222
    unit: m
final: RMSE 24.33 mm
evaluations: 30
