experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.03021058837245927
final_nrmse: 0.2635600448814063
final_rmse_per_effect:
  dx:
    rmse: 0.02244229965421596
    unit: m
  dy:
    rmse: 0.03635522638976028
    unit: m
final: RMSE 30.21 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
