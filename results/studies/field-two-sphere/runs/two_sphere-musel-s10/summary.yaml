experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02128142392117214
final_nrmse: 0.23061339630667319
final_rmse_per_effect:
  dx:
    rmse: 0.01730399623492873
    unit: m
  dy:
    rmse: 0.024624575580643907
    unit: m
final: RMSE 21.28 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
