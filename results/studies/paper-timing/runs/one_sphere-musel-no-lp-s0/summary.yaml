experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024536925468618413
final_nrmse: 0.21616976812293945
final_rmse_per_effect:
  dx:
    rmse: 0.018811916296757072
    unit: m
  dy:
    rmse: 0.029158759029644477
    unit: m
final: RMSE 24.54 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
