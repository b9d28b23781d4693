experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.021427323249689118
final_nrmse: 0.2359879151694607
final_rmse_per_effect:
  dx:
    rmse: 0.017929451087794823
    unit: m
  dy:
    rmse: 0.02442939104815566
    unit: m
final: RMSE 21.43 mm
evaluations: 30
