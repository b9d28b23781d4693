experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023923262372426316
final_nrmse: 0.21410339489252148
final_rmse_per_effect:
  dx:
    rmse: 0.019242822464879794
    unit: m
  dy:
    rmse: 0.02782730221679808
    unit: m
final: RMSE 23.92 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
