experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.03067318054937664
final_nrmse: 0.3318660046860243
final_rmse_per_effect:
  dx:
    rmse: 0.02487051531384416
    unit: m
  dy:
    rmse: 0.035540757983660964
    unit: m
final: RMSE 30.67 mm
evaluations: 30
