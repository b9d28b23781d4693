experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.018476567323378722
final_nrmse: 0.4274795062911088
final_rmse_per_effect:
  dx:
    rmse: 0.02205640289156479
    unit: m
  dy:
    rmse: 0.02138440452945152
    unit: m
  turn:
    rmse: 0.00896509646193416
    unit: m
final: RMSE 18.48 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
