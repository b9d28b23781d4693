experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.020219342908950007
final_nrmse: 0.22504326604284564
final_rmse_per_effect:
  dx:
    rmse: 0.017230724808738242
    unit: m
  dy:
    rmse: 0.022819854905431515
    unit: m
final: RMSE 20.22 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
