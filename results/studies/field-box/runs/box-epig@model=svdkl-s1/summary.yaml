experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.019109403607667313
final_nrmse: 0.416421971224869
final_rmse_per_effect:
  dx:
    rmse: 0.021600063612622785
    unit: m
  dy:
    rmse: 0.02383496839388194
    unit: m
  turn:
    rmse: 0.007799964891939304
    unit: m
final: RMSE 19.11 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
