experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.029866429913779143
final_nrmse: 0.3118555398016784
final_rmse_per_effect:
  dx:
    rmse: 0.022675132753590267
    unit: m
  dy:
    rmse: 0.03563489337989406
    unit: m
final: RMSE 29.87 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
