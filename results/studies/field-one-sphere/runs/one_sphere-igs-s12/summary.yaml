experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.021381859660094035
final_nrmse: 0.1940363437202645
final_rmse_per_effect:
  dx:
    rmse: 0.017900494915295283
    unit: m
  dy:
    rmse: 0.02437088687010385
    unit: m
final: RMSE 21.38 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
