experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.019704498414534484
final_nrmse: 0.2212014821329602
final_rmse_per_effect:
  dx:
    rmse: 0.017040042790523974
    unit: m
  dy:
    rmse: 0.02204929607116508
    unit: m
final: RMSE 19.70 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
