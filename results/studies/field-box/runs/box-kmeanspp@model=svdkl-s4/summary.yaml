experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.018666914406464924
final_nrmse: 0.43728724655603396
final_rmse_per_effect:
  dx:
    rmse: 0.02329796412122156
    unit: m
  dy:
    rmse: 0.020595586314429162
    unit: m
  turn:
    rmse: 0.008853686946466627
    unit: m
final: RMSE 18.67 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
