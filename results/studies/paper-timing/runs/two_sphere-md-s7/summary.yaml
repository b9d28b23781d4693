experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023324139681274027
final_nrmse: 0.24836642473250728
final_rmse_per_effect:
  dx:
    rmse: 0.018371527937508923
    unit: m
  dy:
    rmse: 0.02739558258158586
    unit: m
final: RMSE 23.32 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
