experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.01876425875334619
final_nrmse: 0.2057032119074321
final_rmse_per_effect:
  dx:
    rmse: 0.01557404964898251
    unit: m
  dy:
    rmse: 0.021485897483141964
    unit: m
final: RMSE 18.76 mm
evaluations: 30
