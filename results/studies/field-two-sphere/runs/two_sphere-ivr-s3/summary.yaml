experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023947132642732318
final_nrmse: 0.26676443477419287
final_rmse_per_effect:
  dx:
    rmse: 0.02043787194494002
    unit: m
  dy:
    rmse: 0.02700414253368293
    unit: m
final: RMSE 23.95 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
