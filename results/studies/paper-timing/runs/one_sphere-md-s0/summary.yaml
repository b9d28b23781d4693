experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023335064646481614
final_nrmse: 0.20641907536702392
final_rmse_per_effect:
  dx:
    rmse: 0.018119285297374426
    unit: m
  dy:
    rmse: 0.027581551523134185
    unit: m
final: RMSE 23.34 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
