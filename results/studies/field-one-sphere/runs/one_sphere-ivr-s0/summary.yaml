experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02795603698848415
final_nrmse: 0.25379280451979264
final_rmse_per_effect:
  dx:
    rmse: 0.02342937798337262
    unit: m
  dy:
    rmse: 0.03184563165514609
    unit: m
final: RMSE 27.96 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
