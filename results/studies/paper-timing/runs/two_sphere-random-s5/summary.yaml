experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023352495584712023
final_nrmse: 0.2679175664439087
final_rmse_per_effect:
  dx:
    rmse: 0.020943986608603755
    unit: m
  dy:
    rmse: 0.025534829645145807
    unit: m
final: RMSE 23.35 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
