experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02923993081753124
final_nrmse: 0.33901250649812736
final_rmse_per_effect:
  dx:
    rmse: 0.026680762097883594
    unit: m
  dy:
    rmse: 0.03159246812618736
    unit: m
final: RMSE 29.24 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
