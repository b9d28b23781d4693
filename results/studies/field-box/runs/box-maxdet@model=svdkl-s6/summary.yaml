experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.01833851343164949
final_nrmse: 0.4179707386708786
final_rmse_per_effect:
  dx:
    rmse: 0.021663796728836636
    unit: m
  dy:
    rmse: 0.021616079572805858
    unit: m
  turn:
    rmse: 0.008504601098354872
    unit: m
final: RMSE 18.34 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
