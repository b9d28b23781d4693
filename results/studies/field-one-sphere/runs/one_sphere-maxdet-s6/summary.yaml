experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.03081417638691415
final_nrmse: 0.2740005076396655
final_rmse_per_effect:
  dx:
    rmse: 0.024311393189540387
    unit: m
  dy:
    rmse: 0.03616604891319038
    unit: m
final: RMSE 30.81 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
