experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.023053158157346737
final_nrmse: 0.2058492941551942
final_rmse_per_effect:
  dx:
    rmse: 0.01841861720441574
    unit: m
  dy:
    rmse: 0.026900757281765997
    unit: m
final: RMSE 23.05 mm
evaluations: 30
