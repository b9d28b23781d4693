experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.020329624909120648
final_nrmse: 0.2271364505772784
final_rmse_per_effect:
  dx:
    rmse: 0.017438617873939005
    unit: m
  dy:
    rmse: 0.02285786307898907
    unit: m
final: RMSE 20.33 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
