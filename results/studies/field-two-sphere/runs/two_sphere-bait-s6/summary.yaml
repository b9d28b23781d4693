experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.024371209988922008
final_nrmse: 0.28363926956966795
final_rmse_per_effect:
  dx:
    rmse: 0.02237586516313003
    unit: m
  dy:
    rmse: 0.026215117982753524
    unit: m
final: RMSE 24.37 mm
evaluations: 30
