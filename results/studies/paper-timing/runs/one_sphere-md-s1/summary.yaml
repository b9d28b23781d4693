experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024972246870476254
final_nrmse: 0.22166465267101265
final_rmse_per_effect:
  dx:
    rmse: 0.01959737488017807
    unit: m
  dy:
    rmse: 0.029379740048642185
    unit: m
final: RMSE 24.97 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
