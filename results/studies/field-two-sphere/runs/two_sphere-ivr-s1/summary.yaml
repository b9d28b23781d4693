experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.025310803575646065
final_nrmse: 0.2870282010149959
final_rmse_per_effect:
  dx:
    rmse: 0.022265494384960952
    unit: m
  dy:
    rmse: 0.02802715317479012
    unit: m
final: RMSE 25.31 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
