experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024464164409544634
final_nrmse: 0.2204999550748437
final_rmse_per_effect:
  dx:
    rmse: 0.020088329309299158
    unit: m
  dy:
    rmse: 0.028168239314440895
    unit: m
final: RMSE 24.46 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
