experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.021593530643694216
final_nrmse: 0.23839976956350412
final_rmse_per_effect:
  dx:
    rmse: 0.01814564803764943
    unit: m
  dy:
    rmse: 0.024562096584250934
    unit: m
final: RMSE 21.59 mm
evaluations: 30
