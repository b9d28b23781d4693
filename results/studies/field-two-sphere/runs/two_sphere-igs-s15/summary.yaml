experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023293914242700164
final_nrmse: 0.25325128146968556
final_rmse_per_effect:
  dx:
    rmse: 0.019051778733239925
    unit: m
  dy:
    rmse: 0.02687457178435052
    unit: m
final: RMSE 23.29 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
