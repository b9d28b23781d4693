experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.022857347494937116
final_nrmse: 0.20884599584106756
final_rmse_per_effect:
  dx:
    rmse: 0.019500961013811643
    unit: m
  dy:
    rmse: 0.0257804031882051
    unit: m
final: RMSE 22.86 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
