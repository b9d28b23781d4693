experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.020077546009771473
final_nrmse: 0.44371784321476176
final_rmse_per_effect:
  dx:
    rmse: 0.0230523355284669
    unit: m
  dy:
    rmse: 0.024603255308424065
    unit: m
  turn:
    rmse: 0.00852016527040152
    unit: m
final: RMSE 20.08 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
