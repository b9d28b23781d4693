experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023684127850339146
final_nrmse: 0.21071464100753634
final_rmse_per_effect:
  dx:
    rmse: 0.018716865356780996
    unit: m
  dy:
    rmse: 0.027776874829227145
    unit: m
final: RMSE 23.68 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
