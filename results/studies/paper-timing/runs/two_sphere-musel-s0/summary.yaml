experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.019989279022212245
final_nrmse: 0.22546406129660057
final_rmse_per_effect:
  dx:
    rmse: 0.017425641072152068
    unit: m
  dy:
    rmse: 0.022259595344036157
    unit: m
final: RMSE 19.99 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
