experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.017416380449074443
final_nrmse: 0.3788504843343477
final_rmse_per_effect:
  dx:
    rmse: 0.018373117559858838
    unit: m
  dy:
    rmse: 0.02258005001436082
    unit: m
  turn:
    rmse: 0.00790953957707256
    unit: m
final: RMSE 17.42 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
