experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.020928090918809233
final_nrmse: 0.2365338513774104
final_rmse_per_effect:
  dx:
    rmse: 0.018306750484984497
    unit: m
  dy:
    rmse: 0.02325581358913101
    unit: m
final: RMSE 20.93 mm
evaluations: 30
