experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.020386277019572355
final_nrmse: 0.23464009906052227
final_rmse_per_effect:
  dx:
    rmse: 0.018380800315756066
    unit: m
  dy:
    rmse: 0.02221141060783376
    unit: m
final: RMSE 20.39 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
