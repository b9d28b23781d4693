experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.021390021442809746
final_nrmse: 0.43762508229832636
final_rmse_per_effect:
  dx:
    rmse: 0.02023230743172917
    unit: m
  dy:
    rmse: 0.029787076869274755
    unit: m
  turn:
    rmse: 0.008716813611836351
    unit: m
final: RMSE 21.39 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
