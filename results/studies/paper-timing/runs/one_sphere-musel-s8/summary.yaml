experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024956939168559695
final_nrmse: 0.22124678640798143
final_rmse_per_effect:
  dx:
    rmse: 0.019509115421973363
    unit: m
  dy:
    rmse: 0.029412447038260823
    unit: m
final: RMSE 24.96 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
