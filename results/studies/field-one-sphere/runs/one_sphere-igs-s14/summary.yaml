experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024248463660479197
final_nrmse: 0.21601536432955354
final_rmse_per_effect:
  dx:
    rmse: 0.019237973752343436
    unit: m
  dy:
    rmse: 0.0283879612809956
    unit: m
final: RMSE 24.25 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
