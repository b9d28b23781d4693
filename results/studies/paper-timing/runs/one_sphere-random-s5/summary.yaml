experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.028097156739440736
final_nrmse: 0.24819439823352046
final_rmse_per_effect:
  dx:
    rmse: 0.021721759745103923
    unit: m
  dy:
    rmse: 0.03327259513860291
    unit: m
final: RMSE 28.10 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
