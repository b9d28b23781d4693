experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.019385589585803064
final_nrmse: 0.4287223136705146
final_rmse_per_effect:
  dx:
    rmse: 0.021151775647573652
    unit: m
  dy:
    rmse: 0.024483753575134607
    unit: m
  turn:
    rmse: 0.008975045882578171
    unit: m
final: RMSE 19.39 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
