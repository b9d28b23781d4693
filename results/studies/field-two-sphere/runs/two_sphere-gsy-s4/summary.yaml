experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.026065168263641626
final_nrmse: 0.31308581298737065
final_rmse_per_effect:
  dx:
    rmse: 0.025163846500581986
    unit: m
  dy:
    rmse: 0.02693634760911451
    unit: m
final: RMSE 26.07 mm
evaluations: 30
