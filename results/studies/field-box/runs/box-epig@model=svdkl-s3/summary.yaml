experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.01909013696268939
final_nrmse: 0.4329010102033584
final_rmse_per_effect:
  dx:
    rmse: 0.02372939831972539
    unit: m
  dy:
    rmse: 0.021663877509340932
    unit: m
  turn:
    rmse: 0.007803336107512383
    unit: m
final: RMSE 19.09 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
