experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.020105095329284322
final_nrmse: 0.22478659448579333
final_rmse_per_effect:
  dx:
    rmse: 0.01726687111916688
    unit: m
  dy:
    rmse: 0.022589486009055224
    unit: m
final: RMSE 20.11 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
