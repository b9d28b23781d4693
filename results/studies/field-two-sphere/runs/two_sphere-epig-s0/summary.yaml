experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024002919750231604
final_nrmse: 0.27361821134647907
final_rmse_per_effect:
  dx:
    rmse: 0.021299525836801794
    unit: m
  dy:
    rmse: 0.02643124121564344
    unit: m
final: RMSE 24.00 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
