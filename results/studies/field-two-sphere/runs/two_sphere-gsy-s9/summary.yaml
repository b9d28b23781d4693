experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.02580349484250537
final_nrmse: 0.2907019904239015
final_rmse_per_effect:
  dx:
    rmse: 0.0224495132005002
    unit: m
  dy:
    rmse: 0.02876908148055773
    unit: m
final: RMSE 25.80 mm
evaluations: 30
