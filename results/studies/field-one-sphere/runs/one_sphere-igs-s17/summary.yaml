experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.022137748054364827
final_nrmse: 0.20086143527688438
final_rmse_per_effect:
  dx:
    rmse: 0.018524393306368497
    unit: m
  dy:
    rmse: 0.025238990282260433
    unit: m
final: RMSE 22.14 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
