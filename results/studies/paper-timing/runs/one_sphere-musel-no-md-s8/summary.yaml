experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024241232763038117
final_nrmse: 0.2209303514803886
final_rmse_per_effect:
  dx:
    rmse: 0.02053811246649731
    unit: m
  dy:
    rmse: 0.027449238023251114
    unit: m
final: RMSE 24.24 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
