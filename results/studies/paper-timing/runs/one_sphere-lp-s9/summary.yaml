experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024867196182669627
final_nrmse: 0.22228371264731303
final_rmse_per_effect:
  dx:
    rmse: 0.019930941072740443
    unit: m
  dy:
    rmse: 0.02897434175144807
    unit: m
final: RMSE 24.87 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
