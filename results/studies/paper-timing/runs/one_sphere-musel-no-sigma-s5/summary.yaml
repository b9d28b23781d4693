experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02378895827507688
final_nrmse: 0.20875258655711038
final_rmse_per_effect:
  dx:
    rmse: 0.018010447143919438
    unit: m
  dy:
    rmse: 0.02841571511158538
    unit: m
final: RMSE 23.79 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
