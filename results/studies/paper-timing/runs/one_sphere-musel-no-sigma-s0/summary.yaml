experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023663038479796627
final_nrmse: 0.21270369634017205
final_rmse_per_effect:
  dx:
    rmse: 0.01927928639526097
    unit: m
  dy:
    rmse: 0.027353023530903815
    unit: m
final: RMSE 23.66 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
