experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.026957262967462734
final_nrmse: 0.24279970503508458
final_rmse_per_effect:
  dx:
    rmse: 0.022090654177630207
    unit: m
  dy:
    rmse: 0.031070742691448845
    unit: m
final: RMSE 26.96 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
