experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0165297952535089
final_nrmse: 0.375517046149276
final_rmse_per_effect:
  dx:
    rmse: 0.018751659837250363
    unit: m
  dy:
    rmse: 0.02008156085372835
    unit: m
  turn:
    rmse: 0.008050376413238912
    unit: m
final: RMSE 16.53 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
