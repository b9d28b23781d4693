experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.04316432702118726
final_nrmse: 0.36961405589620094
final_rmse_per_effect:
  dx:
    rmse: 0.030070985446062577
    unit: m
  dy:
    rmse: 0.05312300903268472
    unit: m
final: RMSE 43.16 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
