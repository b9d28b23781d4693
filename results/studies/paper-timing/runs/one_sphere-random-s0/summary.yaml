experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02772183657967013
final_nrmse: 0.24941035849356935
final_rmse_per_effect:
  dx:
    rmse: 0.022644770563984805
    unit: m
  dy:
    rmse: 0.032003356274059196
    unit: m
final: RMSE 27.72 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
