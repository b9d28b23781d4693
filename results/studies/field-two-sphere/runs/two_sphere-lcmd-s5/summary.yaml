experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.021204671239934282
final_nrmse: 0.24797399466405984
final_rmse_per_effect:
  dx:
    rmse: 0.019620255084697807
    unit: m
  dy:
    rmse: 0.022678662994073992
    unit: m
final: RMSE 21.20 mm
evaluations: 30
