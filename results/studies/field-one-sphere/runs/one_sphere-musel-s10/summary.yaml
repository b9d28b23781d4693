experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.026044120928267075
final_nrmse: 0.23786896865999171
final_rmse_per_effect:
  dx:
    rmse: 0.022195654177185727
    unit: m
  dy:
    rmse: 0.029392948227409524
    unit: m
final: RMSE 26.04 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
