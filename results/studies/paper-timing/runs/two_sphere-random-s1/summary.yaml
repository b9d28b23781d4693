experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023080078195094233
final_nrmse: 0.2463975262216627
final_rmse_per_effect:
  dx:
    rmse: 0.018265117411031425
    unit: m
  dy:
    rmse: 0.02705116457649401
    unit: m
final: RMSE 23.08 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
