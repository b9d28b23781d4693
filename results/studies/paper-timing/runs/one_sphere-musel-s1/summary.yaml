experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.022838513837414812
final_nrmse: 0.20682055080222822
final_rmse_per_effect:
  dx:
    rmse: 0.01900728250672484
    unit: m
  dy:
    rmse: 0.026113571956228637
    unit: m
final: RMSE 22.84 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
