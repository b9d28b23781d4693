experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02255430425574995
final_nrmse: 0.20203724562150488
final_rmse_per_effect:
  dx:
    rmse: 0.018190913314998433
    unit: m
  dy:
    rmse: 0.026200838797414375
    unit: m
final: RMSE 22.55 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
