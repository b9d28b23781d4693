experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02509955009402996
final_nrmse: 0.22259592607580433
final_rmse_per_effect:
  dx:
    rmse: 0.019643565993385646
    unit: m
  dy:
    rmse: 0.029565269234507908
    unit: m
final: RMSE 25.10 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
