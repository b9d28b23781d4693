experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.01987973337297206
final_nrmse: 0.21611355258352274
final_rmse_per_effect:
  dx:
    rmse: 0.0162568480684745
    unit: m
  dy:
    rmse: 0.02293736011051524
    unit: m
final: RMSE 19.88 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
