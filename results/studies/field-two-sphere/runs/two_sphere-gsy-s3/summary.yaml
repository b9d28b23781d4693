experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.02859008680056362
final_nrmse: 0.30879614406894074
final_rmse_per_effect:
  dx:
    rmse: 0.023109831329498898
    unit: m
  dy:
    rmse: 0.03317712800182728
    unit: m
final: RMSE 28.59 mm
evaluations: 30
