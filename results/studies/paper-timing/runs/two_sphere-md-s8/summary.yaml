experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02154122868863375
final_nrmse: 0.23524695717447627
final_rmse_per_effect:
  dx:
    rmse: 0.01775895720517191
    unit: m
  dy:
    rmse: 0.024752141439013095
    unit: m
final: RMSE 21.54 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
