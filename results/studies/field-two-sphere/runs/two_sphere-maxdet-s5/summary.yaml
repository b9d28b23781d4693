experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.027839726365053056
final_nrmse: 0.3204035652498955
final_rmse_per_effect:
  dx:
    rmse: 0.025097990851434104
    unit: m
  dy:
    rmse: 0.030334659770358246
    unit: m
final: RMSE 27.84 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
