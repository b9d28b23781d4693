experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.022254360208725014
final_nrmse: 0.24943510394773918
final_rmse_per_effect:
  dx:
    rmse: 0.019193881640248954
    unit: m
  dy:
    rmse: 0.02494209301922113
    unit: m
final: RMSE 22.25 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
