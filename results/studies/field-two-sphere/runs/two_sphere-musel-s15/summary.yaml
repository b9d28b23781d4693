experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.020081044743506273
final_nrmse: 0.21880514320965702
final_rmse_per_effect:
  dx:
    rmse: 0.01648888607741472
    unit: m
  dy:
    rmse: 0.023121707374401255
    unit: m
final: RMSE 20.08 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
