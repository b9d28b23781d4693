experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02442738869735898
final_nrmse: 0.21751744728583594
final_rmse_per_effect:
  dx:
    rmse: 0.019355293283408015
    unit: m
  dy:
    rmse: 0.028614109440221726
    unit: m
final: RMSE 24.43 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
