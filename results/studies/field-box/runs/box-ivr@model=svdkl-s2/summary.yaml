experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.019025950620438038
final_nrmse: 0.4241069206181945
final_rmse_per_effect:
  dx:
    rmse: 0.02087143026427152
    unit: m
  dy:
    rmse: 0.023853041382857106
    unit: m
  turn:
    rmse: 0.009020876151760272
    unit: m
final: RMSE 19.03 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
