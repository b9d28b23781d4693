experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.03224769916842476
final_nrmse: 0.2862534753723803
final_rmse_per_effect:
  dx:
    rmse: 0.025309254775716272
    unit: m
  dy:
    rmse: 0.03793770981506833
    unit: m
final: RMSE 32.25 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
