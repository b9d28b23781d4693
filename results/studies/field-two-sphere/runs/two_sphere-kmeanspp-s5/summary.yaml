experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02164148136551129
final_nrmse: 0.23866255354019403
final_rmse_per_effect:
  dx:
    rmse: 0.01815059125417153
    unit: m
  dy:
    rmse: 0.024642716337927084
    unit: m
final: RMSE 21.64 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
