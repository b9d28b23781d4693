experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02963049574188331
final_nrmse: 0.2654719906180092
final_rmse_per_effect:
  dx:
    rmse: 0.023910737767008493
    unit: m
  dy:
    rmse: 0.03441234045014783
    unit: m
final: RMSE 29.63 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
