experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.022677164788143123
final_nrmse: 0.2541702990212535
final_rmse_per_effect:
  dx:
    rmse: 0.019558048707471652
    unit: m
  dy:
    rmse: 0.02541633994920126
    unit: m
final: RMSE 22.68 mm
evaluations: 30
