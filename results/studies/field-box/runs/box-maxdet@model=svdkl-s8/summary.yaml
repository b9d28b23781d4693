experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.017979535222493976
final_nrmse: 0.4072844038861424
final_rmse_per_effect:
  dx:
    rmse: 0.019661873789206325
    unit: m
  dy:
    rmse: 0.02237407798099888
    unit: m
  turn:
    rmse: 0.0090885870215456
    unit: m
final: RMSE 17.98 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
