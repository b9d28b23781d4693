experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.022929031490406863
final_nrmse: 0.20873170083339776
final_rmse_per_effect:
  dx:
    rmse: 0.019364801536579313
    unit: m
  dy:
    rmse: 0.026009333548267514
    unit: m
final: RMSE 22.93 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
