experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.019154102792072917
final_nrmse: 0.4341958681060474
final_rmse_per_effect:
  dx:
    rmse: 0.02202834085316079
    unit: m
  dy:
    rmse: 0.023091316386808936
    unit: m
  turn:
    rmse: 0.00906544362340549
    unit: m
final: RMSE 19.15 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
