experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02348430974241323
final_nrmse: 0.21094082296959182
final_rmse_per_effect:
  dx:
    rmse: 0.019092469397439492
    unit: m
  dy:
    rmse: 0.027175415736710385
    unit: m
final: RMSE 23.48 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
