experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.026609518622006185
final_nrmse: 0.3127589261253466
final_rmse_per_effect:
  dx:
    rmse: 0.02482226431643545
    unit: m
  dy:
    rmse: 0.02828406188641942
    unit: m
final: RMSE 26.61 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
