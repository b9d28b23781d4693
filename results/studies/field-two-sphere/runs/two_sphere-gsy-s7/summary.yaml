experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.03082925047878861
final_nrmse: 0.3444217813961807
final_rmse_per_effect:
  dx:
    rmse: 0.02644201894607229
    unit: m
  dy:
    rmse: 0.03466561703220252
    unit: m
final: RMSE 30.83 mm
evaluations: 30
