experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02173258297454505
final_nrmse: 0.19240072545555764
final_rmse_per_effect:
  dx:
    rmse: 0.016917649740639366
    unit: m
  dy:
    rmse: 0.02565937358440407
    unit: m
final: RMSE 21.73 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
