experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023774077212721373
final_nrmse: 0.2613601564683038
final_rmse_per_effect:
  dx:
    rmse: 0.019830194422070957
    unit: m
  dy:
    rmse: 0.027151001525095544
    unit: m
final: RMSE 23.77 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
