experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024155855465831738
final_nrmse: 0.2728649854918293
final_rmse_per_effect:
  dx:
    rmse: 0.021110697533196002
    unit: m
  dy:
    rmse: 0.026857944006089086
    unit: m
final: RMSE 24.16 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
