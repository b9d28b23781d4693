experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.021016949407873006
final_nrmse: 0.23257453975080358
final_rmse_per_effect:
  dx:
    rmse: 0.01773269675887098
    unit: m
  dy:
    rmse: 0.023853213420504032
    unit: m
final: RMSE 21.02 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
