experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.040156543557994945
final_nrmse: 0.3743933790789597
final_rmse_per_effect:
  dx:
    rmse: 0.036141726932193766
    unit: m
  dy:
    rmse: 0.0438049261545894
    unit: m
final: RMSE 40.16 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
