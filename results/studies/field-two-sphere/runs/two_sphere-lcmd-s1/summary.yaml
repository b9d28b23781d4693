experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.01965650676962036
final_nrmse: 0.22168781260039658
final_rmse_per_effect:
  dx:
    rmse: 0.017132567331146917
    unit: m
  dy:
    rmse: 0.02189136024581343
    unit: m
final: RMSE 19.66 mm
evaluations: 30
