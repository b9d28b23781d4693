experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.03043170848245776
final_nrmse: 0.2678414821647218
final_rmse_per_effect:
  dx:
    rmse: 0.023259585614485528
    unit: m
  dy:
    rmse: 0.036210073727693505
    unit: m
final: RMSE 30.43 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
