experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.017244620166284006
final_nrmse: 0.4001217903970544
final_rmse_per_effect:
  dx:
    rmse: 0.021107665932221548
    unit: m
  dy:
    rmse: 0.01950887263893775
    unit: m
  turn:
    rmse: 0.00812410618404684
    unit: m
final: RMSE 17.24 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
