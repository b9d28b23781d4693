experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.020012892832668955
final_nrmse: 0.22296661405057724
final_rmse_per_effect:
  dx:
    rmse: 0.017083919105619228
    unit: m
  dy:
    rmse: 0.022564828097205707
    unit: m
final: RMSE 20.01 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
