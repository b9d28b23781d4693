experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.021182417242533873
final_nrmse: 0.23566037651700378
final_rmse_per_effect:
  dx:
    rmse: 0.01803800563429707
    unit: m
  dy:
    rmse: 0.02391693862538974
    unit: m
final: RMSE 21.18 mm
evaluations: 30
