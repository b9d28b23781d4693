experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.026329474342231252
final_nrmse: 0.24184813756140258
final_rmse_per_effect:
  dx:
    rmse: 0.02278839458609236
    unit: m
  dy:
    rmse: 0.02944777598503807
    unit: m
final: RMSE 26.33 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
