experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0222187263698032
final_nrmse: 0.47978506005054544
final_rmse_per_effect:
  dx:
    rmse: 0.02502193186375286
    unit: m
  dy:
    rmse: 0.027909937537503295
    unit: m
  turn:
    rmse: 0.008715142967670488
    unit: m
final: RMSE 22.22 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
