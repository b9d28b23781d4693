experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.030678091566298832
final_nrmse: 0.26928437996108556
final_rmse_per_effect:
  dx:
    rmse: 0.023247833799936928
    unit: m
  dy:
    rmse: 0.03663098180380839
    unit: m
final: RMSE 30.68 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
