experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.027829352956077046
final_nrmse: 0.3086294752688726
final_rmse_per_effect:
  dx:
    rmse: 0.023568936698612795
    unit: m
  dy:
    rmse: 0.03151905764461581
    unit: m
final: RMSE 27.83 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
