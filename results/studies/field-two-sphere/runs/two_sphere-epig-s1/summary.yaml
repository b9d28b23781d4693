experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.027378626929197215
final_nrmse: 0.2964792031969875
final_rmse_per_effect:
  dx:
    rmse: 0.022233982614200804
    unit: m
  dy:
    rmse: 0.0316990290414035
    unit: m
final: RMSE 27.38 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
