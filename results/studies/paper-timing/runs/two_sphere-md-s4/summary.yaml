experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.026022578668053263
final_nrmse: 0.26418113721812214
final_rmse_per_effect:
  dx:
    rmse: 0.01869700471940925
    unit: m
  dy:
    rmse: 0.031698126373532406
    unit: m
final: RMSE 26.02 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
