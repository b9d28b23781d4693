experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.022545821950381968
final_nrmse: 0.20419002626656613
final_rmse_per_effect:
  dx:
    rmse: 0.01876889304573957
    unit: m
  dy:
    rmse: 0.0257751203425753
    unit: m
final: RMSE 22.55 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
