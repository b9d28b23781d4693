experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.021368944954593985
final_nrmse: 0.22310819267786328
final_rmse_per_effect:
  dx:
    rmse: 0.016221000453904073
    unit: m
  dy:
    rmse: 0.025497897192109382
    unit: m
final: RMSE 21.37 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
