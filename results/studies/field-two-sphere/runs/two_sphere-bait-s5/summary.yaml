experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.025192430770025386
final_nrmse: 0.2702932536672806
final_rmse_per_effect:
  dx:
    rmse: 0.020119420639329557
    unit: m
  dy:
    rmse: 0.02940282383280153
    unit: m
final: RMSE 25.19 mm
evaluations: 30
