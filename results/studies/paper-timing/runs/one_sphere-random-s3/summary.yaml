experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.026297266830819403
final_nrmse: 0.23994159972984105
final_rmse_per_effect:
  dx:
    rmse: 0.022350081660239288
    unit: m
  dy:
    rmse: 0.029724843739257305
    unit: m
final: RMSE 26.30 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
