experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0277208991216576
final_nrmse: 0.24597209430181688
final_rmse_per_effect:
  dx:
    rmse: 0.021729894353263564
    unit: m
  dy:
    rmse: 0.03262986649715624
    unit: m
final: RMSE 27.72 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
