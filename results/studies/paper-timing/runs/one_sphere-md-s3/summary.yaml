experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0245026633124282
final_nrmse: 0.21550984377024746
final_rmse_per_effect:
  dx:
    rmse: 0.01868723906897562
    unit: m
  dy:
    rmse: 0.029181297345789448
    unit: m
final: RMSE 24.50 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
