experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.019684291376819908
final_nrmse: 0.21367894194262935
final_rmse_per_effect:
  dx:
    rmse: 0.016055432154097743
    unit: m
  dy:
    rmse: 0.022741278599943713
    unit: m
final: RMSE 19.68 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
