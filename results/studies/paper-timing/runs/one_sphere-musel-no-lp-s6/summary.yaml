experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02565208905061554
final_nrmse: 0.22823012028607628
final_rmse_per_effect:
  dx:
    rmse: 0.02027390945663097
    unit: m
  dy:
    rmse: 0.03008368229897639
    unit: m
final: RMSE 25.65 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
