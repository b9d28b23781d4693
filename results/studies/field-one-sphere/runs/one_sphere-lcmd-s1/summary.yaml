experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.024194087936575345
final_nrmse: 0.22323898688907984
final_rmse_per_effect:
  dx:
    rmse: 0.021193956828377585
    unit: m
  dy:
    rmse: 0.026861198337422513
    unit: m
final: RMSE 24.19 mm
evaluations: 30
