experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02243386693521315
final_nrmse: 0.20208938697651882
final_rmse_per_effect:
  dx:
    rmse: 0.018392049039569945
    unit: m
  dy:
    rmse: 0.0258512921042596
    unit: m
final: RMSE 22.43 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
