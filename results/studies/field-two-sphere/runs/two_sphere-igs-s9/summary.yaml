experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.020249867902666436
final_nrmse: 0.23007928906841277
final_rmse_per_effect:
  dx:
    rmse: 0.01787102636283409
    unit: m
  dy:
    rmse: 0.022377236578491326
    unit: m
final: RMSE 20.25 mm
evaluations: 30
