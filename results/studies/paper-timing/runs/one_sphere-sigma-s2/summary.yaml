experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02978072490446798
final_nrmse: 0.27472472466044984
final_rmse_per_effect:
  dx:
    rmse: 0.02607219360153894
    unit: m
  dy:
    rmse: 0.03307603169177141
    unit: m
final: RMSE 29.78 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
