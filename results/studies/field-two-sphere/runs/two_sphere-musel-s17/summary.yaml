experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0199283206977674
final_nrmse: 0.2229847559154874
final_rmse_per_effect:
  dx:
    rmse: 0.01713797654249876
    unit: m
  dy:
    rmse: 0.02237332545007317
    unit: m
final: RMSE 19.93 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
