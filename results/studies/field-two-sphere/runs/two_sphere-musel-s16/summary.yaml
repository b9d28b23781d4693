experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.020248432829799733
final_nrmse: 0.22249105248543452
final_rmse_per_effect:
  dx:
    rmse: 0.016874796557325242
    unit: m
  dy:
    rmse: 0.023135239468713254
    unit: m
final: RMSE 20.25 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
