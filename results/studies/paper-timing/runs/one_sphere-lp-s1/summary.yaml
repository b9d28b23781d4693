experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.025261701145990797
final_nrmse: 0.2218782519550425
final_rmse_per_effect:
  dx:
    rmse: 0.01918130899503728
    unit: m
  dy:
    rmse: 0.030139417293896142
    unit: m
final: RMSE 25.26 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
