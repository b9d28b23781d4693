experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02797306212250777
final_nrmse: 0.2484580718675293
final_rmse_per_effect:
  dx:
    rmse: 0.021994644030904134
    unit: m
  dy:
    rmse: 0.03288191057364482
    unit: m
final: RMSE 27.97 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
