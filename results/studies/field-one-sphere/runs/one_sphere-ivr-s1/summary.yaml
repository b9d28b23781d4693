experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.027943904926617975
final_nrmse: 0.25095225896047374
final_rmse_per_effect:
  dx:
    rmse: 0.022706051402573754
    unit: m
  dy:
    rmse: 0.03234437933860235
    unit: m
final: RMSE 27.94 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
