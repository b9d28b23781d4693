experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.028177552438872794
final_nrmse: 0.3164403367282054
final_rmse_per_effect:
  dx:
    rmse: 0.024383192016103113
    unit: m
  dy:
    rmse: 0.0315183893940775
    unit: m
final: RMSE 28.18 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
