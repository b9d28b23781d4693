experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.031522191655047285
final_nrmse: 0.28029795706764005
final_rmse_per_effect:
  dx:
    rmse: 0.024870467490294704
    unit: m
  dy:
    rmse: 0.036996715804098905
    unit: m
final: RMSE 31.52 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
