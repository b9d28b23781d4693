experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.019361545771707483
final_nrmse: 0.43236902583825576
final_rmse_per_effect:
  dx:
    rmse: 0.02298474977740326
    unit: m
  dy:
    rmse: 0.02303941851945113
    unit: m
  turn:
    rmse: 0.008092887986714271
    unit: m
final: RMSE 19.36 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
