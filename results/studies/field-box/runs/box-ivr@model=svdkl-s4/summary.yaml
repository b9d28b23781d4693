experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.01806784363431648
final_nrmse: 0.40243494445151473
final_rmse_per_effect:
  dx:
    rmse: 0.020422064722470528
    unit: m
  dy:
    rmse: 0.022262258451430098
    unit: m
  turn:
    rmse: 0.008165294966826782
    unit: m
final: RMSE 18.07 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
