experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.020199022127792128
final_nrmse: 0.2236237649465463
final_rmse_per_effect:
  dx:
    rmse: 0.017055872640483548
    unit: m
  dy:
    rmse: 0.022915021237382174
    unit: m
final: RMSE 20.20 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
