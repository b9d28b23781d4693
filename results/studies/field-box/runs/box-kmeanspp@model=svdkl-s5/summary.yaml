experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.01759963850960237
final_nrmse: 0.39636063725200504
final_rmse_per_effect:
  dx:
    rmse: 0.01951991111710084
    unit: m
  dy:
    rmse: 0.02179615939609558
    unit: m
  turn:
    rmse: 0.008552329072627684
    unit: m
final: RMSE 17.60 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
