experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02386713762436689
final_nrmse: 0.2570311835480139
final_rmse_per_effect:
  dx:
    rmse: 0.01919053330506846
    unit: m
  dy:
    rmse: 0.027766957849717683
    unit: m
final: RMSE 23.87 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
