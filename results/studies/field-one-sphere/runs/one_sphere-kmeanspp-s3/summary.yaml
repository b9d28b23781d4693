experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023203349101586123
final_nrmse: 0.2096159579558402
final_rmse_per_effect:
  dx:
    rmse: 0.019178537228599885
    unit: m
  dy:
    rmse: 0.02662657561218427
    unit: m
final: RMSE 23.20 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
