experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.037911287232267
final_nrmse: 0.34164198658734596
final_rmse_per_effect:
  dx:
    rmse: 0.031114654351924714
    unit: m
  dy:
    rmse: 0.043662451646410784
    unit: m
final: RMSE 37.91 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
