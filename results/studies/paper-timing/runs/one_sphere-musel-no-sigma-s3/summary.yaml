experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02304008495302869
final_nrmse: 0.2116724026103043
final_rmse_per_effect:
  dx:
    rmse: 0.019951226667880573
    unit: m
  dy:
    rmse: 0.02576120307230254
    unit: m
final: RMSE 23.04 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
