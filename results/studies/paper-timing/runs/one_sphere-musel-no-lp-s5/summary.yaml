experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02380359465832865
final_nrmse: 0.21304114707555882
final_rmse_per_effect:
  dx:
    rmse: 0.019148885637631497
    unit: m
  dy:
    rmse: 0.0276865024181989
    unit: m
final: RMSE 23.80 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
