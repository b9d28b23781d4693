experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.022952993051505825
final_nrmse: 0.20114786093969386
final_rmse_per_effect:
  dx:
    rmse: 0.017303005648743194
    unit: m
  dy:
    rmse: 0.02746426360863351
    unit: m
final: RMSE 22.95 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
