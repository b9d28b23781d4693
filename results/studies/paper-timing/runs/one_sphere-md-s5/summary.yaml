experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.027779141849480316
final_nrmse: 0.24711943927204916
final_rmse_per_effect:
  dx:
    rmse: 0.021945503287694325
    unit: m
  dy:
    rmse: 0.032584602640463436
    unit: m
final: RMSE 27.78 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
