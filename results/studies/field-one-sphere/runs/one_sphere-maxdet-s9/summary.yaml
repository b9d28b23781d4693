experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.029082843103669723
final_nrmse: 0.2588519800496054
final_rmse_per_effect:
  dx:
    rmse: 0.023011697761718942
    unit: m
  dy:
    rmse: 0.03408937212840156
    unit: m
final: RMSE 29.08 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
