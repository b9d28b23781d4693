experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02151534940615132
final_nrmse: 0.19730481810713332
final_rmse_per_effect:
  dx:
    rmse: 0.018539673243039397
    unit: m
  dy:
    rmse: 0.024126770114934172
    unit: m
final: RMSE 21.52 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
