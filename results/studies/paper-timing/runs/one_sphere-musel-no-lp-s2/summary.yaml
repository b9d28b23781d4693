experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.025404687108313347
final_nrmse: 0.21914647887034025
final_rmse_per_effect:
  dx:
    rmse: 0.018165745405733253
    unit: m
  dy:
    rmse: 0.030996805448250404
    unit: m
final: RMSE 25.40 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
