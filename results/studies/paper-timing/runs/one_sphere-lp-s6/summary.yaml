experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02459261383115249
final_nrmse: 0.2225875609648316
final_rmse_per_effect:
  dx:
    rmse: 0.02043652814760362
    unit: m
  dy:
    rmse: 0.028141457449261467
    unit: m
final: RMSE 24.59 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
