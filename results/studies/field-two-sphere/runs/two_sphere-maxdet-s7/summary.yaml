experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.031184442323524183
final_nrmse: 0.3438061217506087
final_rmse_per_effect:
  dx:
    rmse: 0.026141439642292846
    unit: m
  dy:
    rmse: 0.03551850249499231
    unit: m
final: RMSE 31.18 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
