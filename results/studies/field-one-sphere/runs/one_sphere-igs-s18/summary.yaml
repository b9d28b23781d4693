experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023935970408594968
final_nrmse: 0.21455792911680485
final_rmse_per_effect:
  dx:
    rmse: 0.019343431068440768
    unit: m
  dy:
    rmse: 0.027779363443080338
    unit: m
final: RMSE 23.94 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
