experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02218030119961609
final_nrmse: 0.23900728922989667
final_rmse_per_effect:
  dx:
    rmse: 0.017853412732271964
    unit: m
  dy:
    rmse: 0.025791222856284463
    unit: m
final: RMSE 22.18 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
