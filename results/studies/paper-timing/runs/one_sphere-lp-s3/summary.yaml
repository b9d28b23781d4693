experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02565093087186837
final_nrmse: 0.23065124675220347
final_rmse_per_effect:
  dx:
    rmse: 0.020919620886505102
    unit: m
  dy:
    rmse: 0.029636294828329045
    unit: m
final: RMSE 25.65 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
