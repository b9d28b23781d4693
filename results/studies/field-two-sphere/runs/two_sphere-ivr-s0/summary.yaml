experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023431108196786638
final_nrmse: 0.26036194586106864
final_rmse_per_effect:
  dx:
    rmse: 0.019911256568809446
    unit: m
  dy:
    rmse: 0.02648727099023389
    unit: m
final: RMSE 23.43 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
