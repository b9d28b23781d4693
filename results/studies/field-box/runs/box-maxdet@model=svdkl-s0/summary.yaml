experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.018173090130841642
final_nrmse: 0.40213679550902814
final_rmse_per_effect:
  dx:
    rmse: 0.020008773397432303
    unit: m
  dy:
    rmse: 0.02282917056639297
    unit: m
  turn:
    rmse: 0.008322353819192203
    unit: m
final: RMSE 18.17 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
