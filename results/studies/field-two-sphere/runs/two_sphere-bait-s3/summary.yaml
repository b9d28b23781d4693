experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.02726351314251656
final_nrmse: 0.29319113524996565
final_rmse_per_effect:
  dx:
    rmse: 0.021865107106951397
    unit: m
  dy:
    rmse: 0.03175713130850911
    unit: m
final: RMSE 27.26 mm
evaluations: 30
