experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02496916474832631
final_nrmse: 0.22187264695177294
final_rmse_per_effect:
  dx:
    rmse: 0.019658440309489555
    unit: m
  dy:
    rmse: 0.029333668387304713
    unit: m
final: RMSE 24.97 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
