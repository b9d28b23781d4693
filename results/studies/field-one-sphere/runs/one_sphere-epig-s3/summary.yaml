experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.026541196152939393
final_nrmse: 0.24000831633761519
final_rmse_per_effect:
  dx:
    rmse: 0.021999633105453654
    unit: m
  dy:
    rmse: 0.0304119438655775
    unit: m
final: RMSE 26.54 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
