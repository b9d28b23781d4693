experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.040020607999989036
final_nrmse: 0.3752115286354001
final_rmse_per_effect:
  dx:
    rmse: 0.03653293108403748
    unit: m
  dy:
    rmse: 0.043227804429400996
    unit: m
final: RMSE 40.02 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
