experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.03122800570236853
final_nrmse: 0.28258341975222023
final_rmse_per_effect:
  dx:
    rmse: 0.02593468609713073
    unit: m
  dy:
    rmse: 0.03574589119517956
    unit: m
final: RMSE 31.23 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
