experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024888917026833497
final_nrmse: 0.22478061313851508
final_rmse_per_effect:
  dx:
    rmse: 0.02055540644802412
    unit: m
  dy:
    rmse: 0.028572568090630822
    unit: m
final: RMSE 24.89 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
