experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02458036438489923
final_nrmse: 0.21913497252076192
final_rmse_per_effect:
  dx:
    rmse: 0.019544928927628973
    unit: m
  dy:
    rmse: 0.028746902090534574
    unit: m
final: RMSE 24.58 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
