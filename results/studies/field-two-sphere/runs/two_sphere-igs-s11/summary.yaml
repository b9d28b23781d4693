experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.019521416231771612
final_nrmse: 0.22333849446855483
final_rmse_per_effect:
  dx:
    rmse: 0.017427171936888843
    unit: m
  dy:
    rmse: 0.02141179725455729
    unit: m
final: RMSE 19.52 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
