experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.030565625859465675
final_nrmse: 0.27908590014168866
final_rmse_per_effect:
  dx:
    rmse: 0.02602871844601203
    unit: m
  dy:
    rmse: 0.03451116898077932
    unit: m
final: RMSE 30.57 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
