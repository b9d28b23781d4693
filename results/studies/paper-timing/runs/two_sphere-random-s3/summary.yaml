experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.021712285398713234
final_nrmse: 0.23760407653863402
final_rmse_per_effect:
  dx:
    rmse: 0.01796528183894225
    unit: m
  dy:
    rmse: 0.02490171325266041
    unit: m
final: RMSE 21.71 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
