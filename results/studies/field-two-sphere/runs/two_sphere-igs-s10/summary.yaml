experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.022906170409098866
final_nrmse: 0.23985796288026984
final_rmse_per_effect:
  dx:
    rmse: 0.017484891724606103
    unit: m
  dy:
    rmse: 0.02727020071433565
    unit: m
final: RMSE 22.91 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
