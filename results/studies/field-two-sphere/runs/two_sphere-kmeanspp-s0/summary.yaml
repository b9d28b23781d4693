experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.021350877238238374
final_nrmse: 0.24355014673827344
final_rmse_per_effect:
  dx:
    rmse: 0.01896736809868294
    unit: m
  dy:
    rmse: 0.02349380482369163
    unit: m
final: RMSE 21.35 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
