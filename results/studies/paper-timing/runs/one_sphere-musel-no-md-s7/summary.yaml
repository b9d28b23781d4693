experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.022970003579302376
final_nrmse: 0.2059975461416995
final_rmse_per_effect:
  dx:
    rmse: 0.018588841284467115
    unit: m
  dy:
    rmse: 0.026640140926189146
    unit: m
final: RMSE 22.97 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
