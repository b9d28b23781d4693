experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.021026792245503315
final_nrmse: 0.2351119091909365
final_rmse_per_effect:
  dx:
    rmse: 0.018061106803029192
    unit: m
  dy:
    rmse: 0.023623048180128847
    unit: m
final: RMSE 21.03 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
