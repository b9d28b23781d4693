experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.021123373100508127
final_nrmse: 0.2386159658748675
final_rmse_per_effect:
  dx:
    rmse: 0.018461275499592554
    unit: m
  dy:
    rmse: 0.023485635806055657
    unit: m
final: RMSE 21.12 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
