experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024088872454357632
final_nrmse: 0.2723472959704309
final_rmse_per_effect:
  dx:
    rmse: 0.021083307426933023
    unit: m
  dy:
    rmse: 0.026758955513735045
    unit: m
final: RMSE 24.09 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
