experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023496726426559825
final_nrmse: 0.2560160825280236
final_rmse_per_effect:
  dx:
    rmse: 0.019292665646579703
    unit: m
  dy:
    rmse: 0.027055227919543984
    unit: m
final: RMSE 23.50 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
