experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.027224238861213477
final_nrmse: 0.31242748170725176
final_rmse_per_effect:
  dx:
    rmse: 0.02442806619680828
    unit: m
  dy:
    rmse: 0.029758829698581405
    unit: m
final: RMSE 27.22 mm
evaluations: 30
