experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.018061641631366733
final_nrmse: 0.41236864427576686
final_rmse_per_effect:
  dx:
    rmse: 0.020799732343782015
    unit: m
  dy:
    rmse: 0.021656184713619065
    unit: m
  turn:
    rmse: 0.008777784078934809
    unit: m
final: RMSE 18.06 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
