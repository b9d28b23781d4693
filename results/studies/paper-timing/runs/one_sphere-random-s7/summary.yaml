experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.029304817247289592
final_nrmse: 0.25981422251155045
final_rmse_per_effect:
  dx:
    rmse: 0.022914094853756117
    unit: m
  dy:
    rmse: 0.03453243236187037
    unit: m
final: RMSE 29.30 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
