experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.029395746910143555
final_nrmse: 0.2544165405055176
final_rmse_per_effect:
  dx:
    rmse: 0.021261171994253973
    unit: m
  dy:
    rmse: 0.03572369575283585
    unit: m
final: RMSE 29.40 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
