experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02556433767421645
final_nrmse: 0.29075316932467477
final_rmse_per_effect:
  dx:
    rmse: 0.022598938320156213
    unit: m
  dy:
    rmse: 0.028219828281626766
    unit: m
final: RMSE 25.56 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
