experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.029568979191063046
final_nrmse: 0.2663192807558696
final_rmse_per_effect:
  dx:
    rmse: 0.02422989724040658
    unit: m
  dy:
    rmse: 0.03408168335810862
    unit: m
final: RMSE 29.57 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
