experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.02018368230455682
final_nrmse: 0.2282428650005456
final_rmse_per_effect:
  dx:
    rmse: 0.017671544683600247
    unit: m
  dy:
    rmse: 0.022416033798111534
    unit: m
final: RMSE 20.18 mm
evaluations: 30
