experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.022743377095992025
final_nrmse: 0.2534289404135632
final_rmse_per_effect:
  dx:
    rmse: 0.019420261450580255
    unit: m
  dy:
    rmse: 0.025639341813940876
    unit: m
final: RMSE 22.74 mm
evaluations: 30
