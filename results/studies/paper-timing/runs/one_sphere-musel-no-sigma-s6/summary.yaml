experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024130457295087084
final_nrmse: 0.21520963989413933
final_rmse_per_effect:
  dx:
    rmse: 0.019210093456333614
    unit: m
  dy:
    rmse: 0.02820514577056765
    unit: m
final: RMSE 24.13 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
