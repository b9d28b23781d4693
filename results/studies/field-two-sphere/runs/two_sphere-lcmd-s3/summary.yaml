experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.02045542390167263
final_nrmse: 0.22763794266499857
final_rmse_per_effect:
  dx:
    rmse: 0.01742757193690328
    unit: m
  dy:
    rmse: 0.023089574928488843
    unit: m
final: RMSE 20.46 mm
evaluations: 30
