experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.03198133394356817
final_nrmse: 0.2784074165661091
final_rmse_per_effect:
  dx:
    rmse: 0.0235888591917605
    unit: m
  dy:
    rmse: 0.03858985830048291
    unit: m
final: RMSE 31.98 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
