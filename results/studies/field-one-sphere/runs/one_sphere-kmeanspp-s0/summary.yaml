experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024427725321654194
final_nrmse: 0.2182391387398268
final_rmse_per_effect:
  dx:
    rmse: 0.01954774738139141
    unit: m
  dy:
    rmse: 0.028483558434536885
    unit: m
final: RMSE 24.43 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
