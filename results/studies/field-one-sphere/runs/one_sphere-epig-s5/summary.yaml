experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.032423291611754196
final_nrmse: 0.29157597968090093
final_rmse_per_effect:
  dx:
    rmse: 0.026450235886706818
    unit: m
  dy:
    rmse: 0.03745563641722396
    unit: m
final: RMSE 32.42 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
