experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.01851362071614346
final_nrmse: 0.4056727472567698
final_rmse_per_effect:
  dx:
    rmse: 0.019905221690304394
    unit: m
  dy:
    rmse: 0.023684325048128473
    unit: m
  turn:
    rmse: 0.008431924604624878
    unit: m
final: RMSE 18.51 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
