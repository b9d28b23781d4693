experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.025462488414732084
final_nrmse: 0.22478214553789172
final_rmse_per_effect:
  dx:
    rmse: 0.019646947781848414
    unit: m
  dy:
    rmse: 0.030177376880670983
    unit: m
final: RMSE 25.46 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
