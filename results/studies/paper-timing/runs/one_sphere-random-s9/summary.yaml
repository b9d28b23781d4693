experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.027111894666836642
final_nrmse: 0.24076865428834351
final_rmse_per_effect:
  dx:
    rmse: 0.021306605096875604
    unit: m
  dy:
    rmse: 0.03187692337878744
    unit: m
final: RMSE 27.11 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
