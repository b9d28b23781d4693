experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.021926109800601237
final_nrmse: 0.24803914099416924
final_rmse_per_effect:
  dx:
    rmse: 0.019209141933911877
    unit: m
  dy:
    rmse: 0.024341681292360876
    unit: m
final: RMSE 21.93 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
