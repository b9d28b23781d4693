experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.033429092020702086
final_nrmse: 0.2972727680328516
final_rmse_per_effect:
  dx:
    rmse: 0.02637995484088126
    unit: m
  dy:
    rmse: 0.03923144617841915
    unit: m
final: RMSE 33.43 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
