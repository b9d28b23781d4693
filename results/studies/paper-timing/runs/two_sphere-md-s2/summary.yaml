experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.021077421061370463
final_nrmse: 0.23398447192955635
final_rmse_per_effect:
  dx:
    rmse: 0.017881616097564113
    unit: m
  dy:
    rmse: 0.023848756003950044
    unit: m
final: RMSE 21.08 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
