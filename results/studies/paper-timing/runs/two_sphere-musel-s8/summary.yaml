experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.020400275154835782
final_nrmse: 0.22890731039295842
final_rmse_per_effect:
  dx:
    rmse: 0.017627993948259993
    unit: m
  dy:
    rmse: 0.022838482483434147
    unit: m
final: RMSE 20.40 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
