experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.025149236908424303
final_nrmse: 0.28116892106038477
final_rmse_per_effect:
  dx:
    rmse: 0.021597083255514057
    unit: m
  dy:
    rmse: 0.028258347952534273
    unit: m
final: RMSE 25.15 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
