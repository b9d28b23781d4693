experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.025378173994786684
final_nrmse: 0.2884336465076708
final_rmse_per_effect:
  dx:
    rmse: 0.022408117338867044
    unit: m
  dy:
    rmse: 0.02803532963863455
    unit: m
final: RMSE 25.38 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
