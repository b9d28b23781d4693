experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02087809645666521
final_nrmse: 0.22958675487852098
final_rmse_per_effect:
  dx:
    rmse: 0.01742307603225796
    unit: m
  dy:
    rmse: 0.02383749661524449
    unit: m
final: RMSE 20.88 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
