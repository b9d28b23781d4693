experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024806466234326776
final_nrmse: 0.2760645613597315
final_rmse_per_effect:
  dx:
    rmse: 0.021135367677903423
    unit: m
  dy:
    rmse: 0.0280003172694422
    unit: m
final: RMSE 24.81 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
