experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.022680164053427498
final_nrmse: 0.201173413990951
final_rmse_per_effect:
  dx:
    rmse: 0.017759251687625537
    unit: m
  dy:
    rmse: 0.02670933661617863
    unit: m
final: RMSE 22.68 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
