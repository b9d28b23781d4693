experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.020507776618608902
final_nrmse: 0.2290597752501258
final_rmse_per_effect:
  dx:
    rmse: 0.01758261641810456
    unit: m
  dy:
    rmse: 0.02306489548147408
    unit: m
final: RMSE 20.51 mm
evaluations: 30
