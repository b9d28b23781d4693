experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024681471562590707
final_nrmse: 0.2205949841507392
final_rmse_per_effect:
  dx:
    rmse: 0.019774476502352818
    unit: m
  dy:
    rmse: 0.028763173608763067
    unit: m
final: RMSE 24.68 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
