experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.022614825530908964
final_nrmse: 0.20382576808147668
final_rmse_per_effect:
  dx:
    rmse: 0.01856826694718686
    unit: m
  dy:
    rmse: 0.026039971777344788
    unit: m
final: RMSE 22.61 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
