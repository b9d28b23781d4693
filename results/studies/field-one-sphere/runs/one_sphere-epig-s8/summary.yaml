experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.030676858185761807
final_nrmse: 0.27209981367001007
final_rmse_per_effect:
  dx:
    rmse: 0.02401971312166136
    unit: m
  dy:
    rmse: 0.036127449921794536
    unit: m
final: RMSE 30.68 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
