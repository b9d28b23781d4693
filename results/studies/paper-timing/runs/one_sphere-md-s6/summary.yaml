experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02549006354555495
final_nrmse: 0.22943155951658226
final_rmse_per_effect:
  dx:
    rmse: 0.020848073449903744
    unit: m
  dy:
    rmse: 0.029408238854788226
    unit: m
final: RMSE 25.49 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
