experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.018886554939403687
final_nrmse: 0.41742446515421205
final_rmse_per_effect:
  dx:
    rmse: 0.02111490271140299
    unit: m
  dy:
    rmse: 0.023530331089078538
    unit: m
  turn:
    rmse: 0.008401801876006995
    unit: m
final: RMSE 18.89 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
