experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02116477906663299
final_nrmse: 0.23379036679259585
final_rmse_per_effect:
  dx:
    rmse: 0.01780180879530568
    unit: m
  dy:
    rmse: 0.02406223907898331
    unit: m
final: RMSE 21.16 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
