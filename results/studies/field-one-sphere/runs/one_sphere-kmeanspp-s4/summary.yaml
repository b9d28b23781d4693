experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02445390523557721
final_nrmse: 0.21716976193770499
final_rmse_per_effect:
  dx:
    rmse: 0.01921924434919551
    unit: m
  dy:
    rmse: 0.028750784496898538
    unit: m
final: RMSE 24.45 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
