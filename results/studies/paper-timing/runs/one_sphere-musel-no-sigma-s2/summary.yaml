experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024921788819066516
final_nrmse: 0.22373409542342418
final_rmse_per_effect:
  dx:
    rmse: 0.02022986268582263
    unit: m
  dy:
    rmse: 0.028860765263538337
    unit: m
final: RMSE 24.92 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
