experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02635884183127197
final_nrmse: 0.2794996376096658
final_rmse_per_effect:
  dx:
    rmse: 0.02060038889280272
    unit: m
  dy:
    rmse: 0.031067685186336617
    unit: m
final: RMSE 26.36 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
