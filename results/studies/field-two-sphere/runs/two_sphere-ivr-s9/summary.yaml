experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023224413150646064
final_nrmse: 0.2649963890578563
final_rmse_per_effect:
  dx:
    rmse: 0.020641434547165223
    unit: m
  dy:
    rmse: 0.025547561766612846
    unit: m
final: RMSE 23.22 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
