experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02604456522175641
final_nrmse: 0.30564588358013967
final_rmse_per_effect:
  dx:
    rmse: 0.024235132909880386
    unit: m
  dy:
    rmse: 0.027736205364488512
    unit: m
final: RMSE 26.04 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
