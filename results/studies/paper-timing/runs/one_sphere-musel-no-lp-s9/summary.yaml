experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023509541509019852
final_nrmse: 0.20605188364388094
final_rmse_per_effect:
  dx:
    rmse: 0.017729973661418694
    unit: m
  dy:
    rmse: 0.028125524313229254
    unit: m
final: RMSE 23.51 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
