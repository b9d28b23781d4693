experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02386845154490073
final_nrmse: 0.27083547884169906
final_rmse_per_effect:
  dx:
    rmse: 0.021017973781744196
    unit: m
  dy:
    rmse: 0.026413078889301455
    unit: m
final: RMSE 23.87 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
