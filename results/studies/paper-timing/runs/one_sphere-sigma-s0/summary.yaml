experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.04916229187014265
final_nrmse: 0.4281236031609571
final_rmse_per_effect:
  dx:
    rmse: 0.03630365083419895
    unit: m
  dy:
    rmse: 0.05929508259509174
    unit: m
final: RMSE 49.16 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
