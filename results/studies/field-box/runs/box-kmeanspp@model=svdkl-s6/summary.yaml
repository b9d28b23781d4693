experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0177618821453418
final_nrmse: 0.40076611011724844
final_rmse_per_effect:
  dx:
    rmse: 0.018750267618183807
    unit: m
  dy:
    rmse: 0.022580293331421253
    unit: m
  turn:
    rmse: 0.009220151264946616
    unit: m
final: RMSE 17.76 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
