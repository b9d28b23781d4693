experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02706395246636455
final_nrmse: 0.32225892784650073
final_rmse_per_effect:
  dx:
    rmse: 0.025772764087052032
    unit: m
  dy:
    rmse: 0.028296283811066723
    unit: m
final: RMSE 27.06 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
