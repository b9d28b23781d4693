experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02201704157732443
final_nrmse: 0.5143242007093718
final_rmse_per_effect:
  dx:
    rmse: 0.02969002288975265
    unit: m
  dy:
    rmse: 0.022339245764963114
    unit: m
  turn:
    rmse: 0.008585510987206543
    unit: m
final: RMSE 22.02 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
