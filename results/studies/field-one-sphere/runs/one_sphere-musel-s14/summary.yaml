experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023004314945596085
final_nrmse: 0.20635398579533953
final_rmse_per_effect:
  dx:
    rmse: 0.018629497949593475
    unit: m
  dy:
    rmse: 0.026670935836195248
    unit: m
final: RMSE 23.00 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
