experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.019587588521769422
final_nrmse: 0.2186686573490789
final_rmse_per_effect:
  dx:
    rmse: 0.01677880600785912
    unit: m
  dy:
    rmse: 0.022041300259897048
    unit: m
final: RMSE 19.59 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
