experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.01803633028108549
final_nrmse: 0.40625445453618186
final_rmse_per_effect:
  dx:
    rmse: 0.020111517849801284
    unit: m
  dy:
    rmse: 0.02226355742799947
    unit: m
  turn:
    rmse: 0.008705658530662543
    unit: m
final: RMSE 18.04 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
