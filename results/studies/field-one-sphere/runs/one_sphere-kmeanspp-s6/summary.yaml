experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02318265070658808
final_nrmse: 0.20655725698205532
final_rmse_per_effect:
  dx:
    rmse: 0.018402199578928708
    unit: m
  dy:
    rmse: 0.027133551891055725
    unit: m
final: RMSE 23.18 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
