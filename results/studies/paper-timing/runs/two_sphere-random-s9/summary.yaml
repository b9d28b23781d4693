experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024341765973407287
final_nrmse: 0.26325072358427914
final_rmse_per_effect:
  dx:
    rmse: 0.019721638713822452
    unit: m
  dy:
    rmse: 0.028215246017883975
    unit: m
final: RMSE 24.34 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
