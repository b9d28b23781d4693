experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.023325354681590162
final_nrmse: 0.21203000690581572
final_rmse_per_effect:
  dx:
    rmse: 0.019619750516482577
    unit: m
  dy:
    rmse: 0.02651810196290342
    unit: m
final: RMSE 23.33 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
