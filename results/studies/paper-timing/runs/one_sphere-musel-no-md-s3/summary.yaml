experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023457151702197022
final_nrmse: 0.21750466600356927
final_rmse_per_effect:
  dx:
    rmse: 0.020815239318048344
    unit: m
  dy:
    rmse: 0.025830248626216166
    unit: m
final: RMSE 23.46 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
