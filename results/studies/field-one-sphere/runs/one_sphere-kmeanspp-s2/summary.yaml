experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023876996035625552
final_nrmse: 0.21570929344708945
final_rmse_per_effect:
  dx:
    rmse: 0.01973734342260205
    unit: m
  dy:
    rmse: 0.02739815968251929
    unit: m
final: RMSE 23.88 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
