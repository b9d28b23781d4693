experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.019847076925792625
final_nrmse: 0.4368749175360786
final_rmse_per_effect:
  dx:
    rmse: 0.022863974942644628
    unit: m
  dy:
    rmse: 0.02432353508893517
    unit: m
  turn:
    rmse: 0.008205100736398544
    unit: m
final: RMSE 19.85 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
