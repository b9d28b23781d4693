experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.026621526219116936
final_nrmse: 0.23912201176692263
final_rmse_per_effect:
  dx:
    rmse: 0.021643537169929505
    unit: m
  dy:
    rmse: 0.030805334201143487
    unit: m
final: RMSE 26.62 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
