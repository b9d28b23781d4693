experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.018179074254800306
final_nrmse: 0.42491772616337087
final_rmse_per_effect:
  dx:
    rmse: 0.022299739845749834
    unit: m
  dy:
    rmse: 0.020413199283161272
    unit: m
  turn:
    rmse: 0.008801086303545093
    unit: m
final: RMSE 18.18 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
