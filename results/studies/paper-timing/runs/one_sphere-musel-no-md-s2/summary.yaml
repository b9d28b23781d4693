experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.022839936411993535
final_nrmse: 0.21109466828789317
final_rmse_per_effect:
  dx:
    rmse: 0.020095728298854115
    unit: m
  dy:
    rmse: 0.02528808206935532
    unit: m
final: RMSE 22.84 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
