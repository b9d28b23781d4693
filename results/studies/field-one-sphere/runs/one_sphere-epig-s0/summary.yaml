experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0252792043469714
final_nrmse: 0.22405483220884245
final_rmse_per_effect:
  dx:
    rmse: 0.019747796562892304
    unit: m
  dy:
    rmse: 0.02980102138757148
    unit: m
final: RMSE 25.28 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
