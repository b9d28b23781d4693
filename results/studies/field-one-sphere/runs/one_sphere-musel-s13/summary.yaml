experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024217828278752723
final_nrmse: 0.21589865944475967
final_rmse_per_effect:
  dx:
    rmse: 0.019255512578595427
    unit: m
  dy:
    rmse: 0.02832369411665547
    unit: m
final: RMSE 24.22 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
