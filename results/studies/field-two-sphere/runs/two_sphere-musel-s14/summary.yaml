experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02052632807522346
final_nrmse: 0.22297014989909406
final_rmse_per_effect:
  dx:
    rmse: 0.0167624574548688
    unit: m
  dy:
    rmse: 0.02369979553871989
    unit: m
final: RMSE 20.53 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
