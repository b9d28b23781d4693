experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023042431803415482
final_nrmse: 0.20667965643222233
final_rmse_per_effect:
  dx:
    rmse: 0.01865606942715859
    unit: m
  dy:
    rmse: 0.026718128683707314
    unit: m
final: RMSE 23.04 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
