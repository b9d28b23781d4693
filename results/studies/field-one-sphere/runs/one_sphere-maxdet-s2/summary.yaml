experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.03095503909767677
final_nrmse: 0.2711858410339458
final_rmse_per_effect:
  dx:
    rmse: 0.02331095956884469
    unit: m
  dy:
    rmse: 0.03705439319510014
    unit: m
final: RMSE 30.96 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
