experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02117052730176135
final_nrmse: 0.23796129006002095
final_rmse_per_effect:
  dx:
    rmse: 0.018347399991459127
    unit: m
  dy:
    rmse: 0.023659149731608112
    unit: m
final: RMSE 21.17 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
