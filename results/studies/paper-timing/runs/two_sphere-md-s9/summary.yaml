experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.022887563536699282
final_nrmse: 0.24191945716217436
final_rmse_per_effect:
  dx:
    rmse: 0.017781647351001326
    unit: m
  dy:
    rmse: 0.027046148464754078
    unit: m
final: RMSE 22.89 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
