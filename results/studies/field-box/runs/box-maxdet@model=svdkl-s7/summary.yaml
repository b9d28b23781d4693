experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.019188582419882496
final_nrmse: 0.4333863108576262
final_rmse_per_effect:
  dx:
    rmse: 0.021936382560423694
    unit: m
  dy:
    rmse: 0.023278083388638578
    unit: m
  turn:
    rmse: 0.009029454012740577
    unit: m
final: RMSE 19.19 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
