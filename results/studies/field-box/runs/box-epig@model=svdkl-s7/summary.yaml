experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024451093455306695
final_nrmse: 0.5330202539187995
final_rmse_per_effect:
  dx:
    rmse: 0.02988352190983974
    unit: m
  dy:
    rmse: 0.028878967206303955
    unit: m
  turn:
    rmse: 0.008157713211542544
    unit: m
final: RMSE 24.45 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
