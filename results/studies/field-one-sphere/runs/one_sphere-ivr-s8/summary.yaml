experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.028800668975688646
final_nrmse: 0.2510368639489914
final_rmse_per_effect:
  dx:
    rmse: 0.021332362832571394
    unit: m
  dy:
    rmse: 0.034697080033828674
    unit: m
final: RMSE 28.80 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
