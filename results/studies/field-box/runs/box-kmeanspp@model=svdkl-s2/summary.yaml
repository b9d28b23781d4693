experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.017335257295658317
final_nrmse: 0.3947793648456156
final_rmse_per_effect:
  dx:
    rmse: 0.02005304792761312
    unit: m
  dy:
    rmse: 0.020754969417349434
    unit: m
  turn:
    rmse: 0.008284923042356304
    unit: m
final: RMSE 17.34 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
