experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.030292740862638994
final_nrmse: 0.3350255727538547
final_rmse_per_effect:
  dx:
    rmse: 0.02553314217546081
    unit: m
  dy:
    rmse: 0.03439998471787012
    unit: m
final: RMSE 30.29 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
