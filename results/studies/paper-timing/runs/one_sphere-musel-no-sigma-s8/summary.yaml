experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023615035250398955
final_nrmse: 0.21206910279961572
final_rmse_per_effect:
  dx:
    rmse: 0.01918663222892654
    unit: m
  dy:
    rmse: 0.02733519569103339
    unit: m
final: RMSE 23.62 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
