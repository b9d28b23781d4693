experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.01962032928950847
final_nrmse: 0.21951874188252407
final_rmse_per_effect:
  dx:
    rmse: 0.016870511621997517
    unit: m
  dy:
    rmse: 0.022029536546862183
    unit: m
final: RMSE 19.62 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
