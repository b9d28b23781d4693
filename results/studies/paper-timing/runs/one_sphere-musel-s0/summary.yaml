experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024098326708054115
final_nrmse: 0.21719430401954054
final_rmse_per_effect:
  dx:
    rmse: 0.019785755621240252
    unit: m
  dy:
    rmse: 0.027748559868086622
    unit: m
final: RMSE 24.10 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
