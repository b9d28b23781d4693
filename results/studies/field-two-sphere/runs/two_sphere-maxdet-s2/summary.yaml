experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.031545082424770714
final_nrmse: 0.37231578564422846
final_rmse_per_effect:
  dx:
    rmse: 0.029622592984813276
    unit: m
  dy:
    rmse: 0.033356954825452055
    unit: m
final: RMSE 31.55 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
