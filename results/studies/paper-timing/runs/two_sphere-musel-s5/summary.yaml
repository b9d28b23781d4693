experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02040518657253392
final_nrmse: 0.2252048310915842
final_rmse_per_effect:
  dx:
    rmse: 0.01713707774363326
    unit: m
  dy:
    rmse: 0.023217748481032918
    unit: m
final: RMSE 20.41 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
