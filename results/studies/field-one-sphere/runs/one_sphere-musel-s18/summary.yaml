experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024885740753459968
final_nrmse: 0.2231374842599499
final_rmse_per_effect:
  dx:
    rmse: 0.020128437381920175
    unit: m
  dy:
    rmse: 0.028869468201872913
    unit: m
final: RMSE 24.89 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
