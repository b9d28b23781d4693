experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02655713191595787
final_nrmse: 0.30670224268899465
final_rmse_per_effect:
  dx:
    rmse: 0.024078058084841585
    unit: m
  dy:
    rmse: 0.02882376849175294
    unit: m
final: RMSE 26.56 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
