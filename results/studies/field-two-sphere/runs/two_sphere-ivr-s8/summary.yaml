experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02418219184107778
final_nrmse: 0.26921269609757564
final_rmse_per_effect:
  dx:
    rmse: 0.020616064261784885
    unit: m
  dy:
    rmse: 0.02728616313869244
    unit: m
final: RMSE 24.18 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
