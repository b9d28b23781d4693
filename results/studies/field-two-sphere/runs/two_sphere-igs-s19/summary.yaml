experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02081837913909609
final_nrmse: 0.238356396874174
final_rmse_per_effect:
  dx:
    rmse: 0.018608231090841452
    unit: m
  dy:
    rmse: 0.022815423634641226
    unit: m
final: RMSE 20.82 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
