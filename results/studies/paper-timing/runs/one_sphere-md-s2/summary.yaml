experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023695846201007342
final_nrmse: 0.21118162537655016
final_rmse_per_effect:
  dx:
    rmse: 0.018823447603866113
    unit: m
  dy:
    rmse: 0.027724791697469935
    unit: m
final: RMSE 23.70 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
