experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.026953319016067644
final_nrmse: 0.24036500618671186
final_rmse_per_effect:
  dx:
    rmse: 0.02145185028546577
    unit: m
  dy:
    rmse: 0.03150842635381512
    unit: m
final: RMSE 26.95 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
