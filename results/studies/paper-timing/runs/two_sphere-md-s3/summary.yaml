experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02296779980935587
final_nrmse: 0.25559215265663304
final_rmse_per_effect:
  dx:
    rmse: 0.019567437016691686
    unit: m
  dy:
    rmse: 0.025925953497665227
    unit: m
final: RMSE 22.97 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
