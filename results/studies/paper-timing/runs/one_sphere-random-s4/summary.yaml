experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.030817484301415333
final_nrmse: 0.27650184644553294
final_rmse_per_effect:
  dx:
    rmse: 0.024973183068193842
    unit: m
  dy:
    rmse: 0.03571798993194381
    unit: m
final: RMSE 30.82 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
