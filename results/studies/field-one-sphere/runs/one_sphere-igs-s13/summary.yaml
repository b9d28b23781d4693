experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.021708266313885328
final_nrmse: 0.19574110282158994
final_rmse_per_effect:
  dx:
    rmse: 0.017846472841016002
    unit: m
  dy:
    rmse: 0.024980013207442774
    unit: m
final: RMSE 21.71 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
