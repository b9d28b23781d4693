experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0230009612332028
final_nrmse: 0.21284305162279613
final_rmse_per_effect:
  dx:
    rmse: 0.02030257802750695
    unit: m
  dy:
    rmse: 0.02541444000444604
    unit: m
final: RMSE 23.00 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
