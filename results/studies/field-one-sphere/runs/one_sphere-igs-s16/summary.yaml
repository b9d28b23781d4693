experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.022022926486257324
final_nrmse: 0.19738192144283365
final_rmse_per_effect:
  dx:
    rmse: 0.0177900730325063
    unit: m
  dy:
    rmse: 0.025564269665614963
    unit: m
final: RMSE 22.02 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
