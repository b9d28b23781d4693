experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024873389910008387
final_nrmse: 0.22990478972193032
final_rmse_per_effect:
  dx:
    rmse: 0.02188893423402244
    unit: m
  dy:
    rmse: 0.02753625990088806
    unit: m
final: RMSE 24.87 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
