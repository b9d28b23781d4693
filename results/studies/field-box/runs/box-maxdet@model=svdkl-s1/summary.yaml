experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.019784651455546268
final_nrmse: 0.43158800259923186
final_rmse_per_effect:
  dx:
    rmse: 0.020991068805833447
    unit: m
  dy:
    rmse: 0.025541576026124974
    unit: m
  turn:
    rmse: 0.009016663692452445
    unit: m
final: RMSE 19.78 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
