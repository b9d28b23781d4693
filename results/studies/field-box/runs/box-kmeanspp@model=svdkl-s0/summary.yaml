experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.016114024627836496
final_nrmse: 0.3651245384725394
final_rmse_per_effect:
  dx:
    rmse: 0.017027530137958057
    unit: m
  dy:
    rmse: 0.020426492661169554
    unit: m
  turn:
    rmse: 0.008473900169560575
    unit: m
final: RMSE 16.11 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
