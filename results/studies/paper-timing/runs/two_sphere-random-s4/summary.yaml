experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02547524917997958
final_nrmse: 0.2760994042947712
final_rmse_per_effect:
  dx:
    rmse: 0.020719409004592675
    unit: m
  dy:
    rmse: 0.029473424165924512
    unit: m
final: RMSE 25.48 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
