experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0287321829773315
final_nrmse: 0.25041985291063923
final_rmse_per_effect:
  dx:
    rmse: 0.0212759989316154
    unit: m
  dy:
    rmse: 0.034618037881249404
    unit: m
final: RMSE 28.73 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
