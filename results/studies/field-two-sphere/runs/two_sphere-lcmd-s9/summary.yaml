experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.020972774060017584
final_nrmse: 0.23730403228363714
final_rmse_per_effect:
  dx:
    rmse: 0.01838038658360931
    unit: m
  dy:
    rmse: 0.023278227866016094
    unit: m
final: RMSE 20.97 mm
evaluations: 30
