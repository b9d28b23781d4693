experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.02154074485577108
final_nrmse: 0.2338455201135982
final_rmse_per_effect:
  dx:
    rmse: 0.017571551087641486
    unit: m
  dy:
    rmse: 0.024884693493335674
    unit: m
final: RMSE 21.54 mm
evaluations: 30
