experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.027414718481511807
final_nrmse: 0.3189119578572141
final_rmse_per_effect:
  dx:
    rmse: 0.02515119257204025
    unit: m
  dy:
    rmse: 0.029505102796723793
    unit: m
final: RMSE 27.41 mm
evaluations: 30
