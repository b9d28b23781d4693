experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.03793899214438396
final_nrmse: 0.3417283646152856
final_rmse_per_effect:
  dx:
    rmse: 0.031094569505620284
    unit: m
  dy:
    rmse: 0.04372484416351192
    unit: m
final: RMSE 37.94 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
