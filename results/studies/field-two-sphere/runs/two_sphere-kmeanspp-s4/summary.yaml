experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023113124478284064
final_nrmse: 0.2522192618749289
final_rmse_per_effect:
  dx:
    rmse: 0.01902891938861172
    unit: m
  dy:
    rmse: 0.026576931222378253
    unit: m
final: RMSE 23.11 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
