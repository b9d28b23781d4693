experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.022728633870454054
final_nrmse: 0.20588180680363724
final_rmse_per_effect:
  dx:
    rmse: 0.01893045805728562
    unit: m
  dy:
    rmse: 0.02597728532729417
    unit: m
final: RMSE 22.73 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
