experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.022055259998287398
final_nrmse: 0.19698926430445543
final_rmse_per_effect:
  dx:
    rmse: 0.017634813448826465
    unit: m
  dy:
    rmse: 0.025727074101211004
    unit: m
final: RMSE 22.06 mm
evaluations: 30
