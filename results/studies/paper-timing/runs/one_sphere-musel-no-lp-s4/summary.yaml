experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023917460710322785
final_nrmse: 0.20895848925801444
final_rmse_per_effect:
  dx:
    rmse: 0.017851427751035667
    unit: m
  dy:
    rmse: 0.02873006057963017
    unit: m
final: RMSE 23.92 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
