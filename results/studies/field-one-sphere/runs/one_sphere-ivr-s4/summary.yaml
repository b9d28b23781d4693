experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.026032575537237396
final_nrmse: 0.23134467089979868
final_rmse_per_effect:
  dx:
    rmse: 0.020501788288337604
    unit: m
  dy:
    rmse: 0.030578859612224434
    unit: m
final: RMSE 26.03 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
