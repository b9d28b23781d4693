experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.026389546294211978
final_nrmse: 0.2984698429960041
final_rmse_per_effect:
  dx:
    rmse: 0.023111425251792037
    unit: m
  dy:
    rmse: 0.029303213647304024
    unit: m
final: RMSE 26.39 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
