experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.02780991342554393
final_nrmse: 0.3169998330117594
final_rmse_per_effect:
  dx:
    rmse: 0.024675709834534848
    unit: m
  dy:
    rmse: 0.0306250210389207
    unit: m
final: RMSE 27.81 mm
evaluations: 30
