experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.025167588458343493
final_nrmse: 0.22898166857205304
final_rmse_per_effect:
  dx:
    rmse: 0.021222307772010167
    unit: m
  dy:
    rmse: 0.02857321596263129
    unit: m
final: RMSE 25.17 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
