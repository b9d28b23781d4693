experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.025867044460727746
final_nrmse: 0.23148386649885352
final_rmse_per_effect:
  dx:
    rmse: 0.0208021762977745
    unit: m
  dy:
    rmse: 0.030091152180380883
    unit: m
final: RMSE 25.87 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
