experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.01753942598325358
final_nrmse: 0.39297694601865885
final_rmse_per_effect:
  dx:
    rmse: 0.019505525125210414
    unit: m
  dy:
    rmse: 0.021751850306497324
    unit: m
  turn:
    rmse: 0.008323814588252841
    unit: m
final: RMSE 17.54 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
