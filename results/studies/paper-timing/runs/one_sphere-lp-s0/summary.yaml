experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.026956846061003466
final_nrmse: 0.2362357523980709
final_rmse_per_effect:
  dx:
    rmse: 0.020321359814830735
    unit: m
  dy:
    rmse: 0.03225500634613887
    unit: m
final: RMSE 26.96 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
