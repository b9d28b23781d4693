experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02698262945596633
final_nrmse: 0.2454693029807993
final_rmse_per_effect:
  dx:
    rmse: 0.022746096023664134
    unit: m
  dy:
    rmse: 0.030638859319469004
    unit: m
final: RMSE 26.98 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
