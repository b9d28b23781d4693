experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02382163248783565
final_nrmse: 0.20979502796969915
final_rmse_per_effect:
  dx:
    rmse: 0.018243476194773244
    unit: m
  dy:
    rmse: 0.02832165117188186
    unit: m
final: RMSE 23.82 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
