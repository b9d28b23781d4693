experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.027689424585789626
final_nrmse: 0.25112415776334734
final_rmse_per_effect:
  dx:
    rmse: 0.02314167573818171
    unit: m
  dy:
    rmse: 0.031589101155511085
    unit: m
final: RMSE 27.69 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
