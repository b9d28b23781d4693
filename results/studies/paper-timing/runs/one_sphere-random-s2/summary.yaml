experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.027965772252415654
final_nrmse: 0.252728851499252
final_rmse_per_effect:
  dx:
    rmse: 0.02313830262278397
    unit: m
  dy:
    rmse: 0.032074721933080454
    unit: m
final: RMSE 27.97 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
