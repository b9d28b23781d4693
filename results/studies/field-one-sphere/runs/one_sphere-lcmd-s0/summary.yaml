experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.024356208590247053
final_nrmse: 0.2172159320102473
final_rmse_per_effect:
  dx:
    rmse: 0.01938791594214578
    unit: m
  dy:
    rmse: 0.028470309257251546
    unit: m
final: RMSE 24.36 mm
evaluations: 30
