experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.03136191197585966
final_nrmse: 0.2737360281539163
final_rmse_per_effect:
  dx:
    rmse: 0.023334486229748163
    unit: m
  dy:
    rmse: 0.03771791083764898
    unit: m
final: RMSE 31.36 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
