experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.01772937584639519
final_nrmse: 0.40731784299758267
final_rmse_per_effect:
  dx:
    rmse: 0.020755383849381987
    unit: m
  dy:
    rmse: 0.020926659407319945
    unit: m
  turn:
    rmse: 0.008618658307594403
    unit: m
final: RMSE 17.73 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
