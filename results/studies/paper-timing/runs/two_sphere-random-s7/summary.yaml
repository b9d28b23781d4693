experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.022414292885586388
final_nrmse: 0.24513251798718683
final_rmse_per_effect:
  dx:
    rmse: 0.018525609479941
    unit: m
  dy:
    rmse: 0.025721641559558688
    unit: m
final: RMSE 22.41 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
