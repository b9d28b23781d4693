experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.021746424162888457
final_nrmse: 0.49033344482476127
final_rmse_per_effect:
  dx:
    rmse: 0.027567997970670468
    unit: m
  dy:
    rmse: 0.02433464742590633
    unit: m
  turn:
    rmse: 0.008157898881618799
    unit: m
final: RMSE 21.75 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
