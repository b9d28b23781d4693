experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024568673474533377
final_nrmse: 0.22041933921613655
final_rmse_per_effect:
  dx:
    rmse: 0.019905002144298068
    unit: m
  dy:
    rmse: 0.02847859410560796
    unit: m
final: RMSE 24.57 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
