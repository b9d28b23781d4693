experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02550863621836482
final_nrmse: 0.2302086019637944
final_rmse_per_effect:
  dx:
    rmse: 0.021023095659719222
    unit: m
  dy:
    rmse: 0.02931570385175912
    unit: m
final: RMSE 25.51 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
