experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0226961578838006
final_nrmse: 0.24900077560681141
final_rmse_per_effect:
  dx:
    rmse: 0.018863323587317776
    unit: m
  dy:
    rmse: 0.025969331693614078
    unit: m
final: RMSE 22.70 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
