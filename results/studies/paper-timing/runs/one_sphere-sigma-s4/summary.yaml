experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.03834114576382399
final_nrmse: 0.35802232919169263
final_rmse_per_effect:
  dx:
    rmse: 0.03464480654471667
    unit: m
  dy:
    rmse: 0.041711201090891076
    unit: m
final: RMSE 38.34 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
