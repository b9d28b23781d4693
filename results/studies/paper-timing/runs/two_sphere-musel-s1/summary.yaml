experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.019431050716628533
final_nrmse: 0.2208601717979882
final_rmse_per_effect:
  dx:
    rmse: 0.0171593461881017
    unit: m
  dy:
    rmse: 0.021463650721656354
    unit: m
final: RMSE 19.43 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
