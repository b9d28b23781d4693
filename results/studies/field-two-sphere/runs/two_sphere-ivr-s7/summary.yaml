experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02353315284077638
final_nrmse: 0.2629121874364804
final_rmse_per_effect:
  dx:
    rmse: 0.020184445767263574
    unit: m
  dy:
    rmse: 0.02646141935579189
    unit: m
final: RMSE 23.53 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
