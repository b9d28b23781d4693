experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.022550414979913502
final_nrmse: 0.2037145571902999
final_rmse_per_effect:
  dx:
    rmse: 0.018638108124427885
    unit: m
  dy:
    rmse: 0.025877854568622002
    unit: m
final: RMSE 22.55 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
