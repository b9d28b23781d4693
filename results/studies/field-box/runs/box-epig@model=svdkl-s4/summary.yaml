experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.017302273605989037
final_nrmse: 0.39249893970538247
final_rmse_per_effect:
  dx:
    rmse: 0.018312363126030275
    unit: m
  dy:
    rmse: 0.021900397618424886
    unit: m
  turn:
    rmse: 0.009117892119608072
    unit: m
final: RMSE 17.30 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
