experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.025908853974235174
final_nrmse: 0.23415533776850267
final_rmse_per_effect:
  dx:
    rmse: 0.02144036631649854
    unit: m
  dy:
    rmse: 0.029712760234129013
    unit: m
final: RMSE 25.91 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
