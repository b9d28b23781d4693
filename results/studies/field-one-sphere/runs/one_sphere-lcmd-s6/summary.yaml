experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.02375312576355239
final_nrmse: 0.2156622160234224
final_rmse_per_effect:
  dx:
    rmse: 0.01991337291880066
    unit: m
  dy:
    rmse: 0.027053272372765717
    unit: m
final: RMSE 23.75 mm
evaluations: 30
