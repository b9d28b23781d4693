experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02181087856531074
final_nrmse: 0.47994580099286305
final_rmse_per_effect:
  dx:
    rmse: 0.026419968249719938
    unit: m
  dy:
    rmse: 0.025794290121543686
    unit: m
  turn:
    rmse: 0.007986435136005204
    unit: m
final: RMSE 21.81 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
