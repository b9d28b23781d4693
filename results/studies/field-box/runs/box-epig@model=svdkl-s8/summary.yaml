experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.01799698945852146
final_nrmse: 0.40108937856464816
final_rmse_per_effect:
  dx:
    rmse: 0.01994776937290487
    unit: m
  dy:
    rmse: 0.022431470567141808
    unit: m
  turn:
    rmse: 0.008401816110297005
    unit: m
final: RMSE 18.00 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
