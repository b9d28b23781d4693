experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02174637447837404
final_nrmse: 0.24613845722172875
final_rmse_per_effect:
  dx:
    rmse: 0.019068944868191665
    unit: m
  dy:
    rmse: 0.024128509019854978
    unit: m
final: RMSE 21.75 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
