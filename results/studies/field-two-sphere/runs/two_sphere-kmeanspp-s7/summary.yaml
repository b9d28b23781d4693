experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02057772459690996
final_nrmse: 0.22701111845800842
final_rmse_per_effect:
  dx:
    rmse: 0.01726899376949959
    unit: m
  dy:
    rmse: 0.02342364944583849
    unit: m
final: RMSE 20.58 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
