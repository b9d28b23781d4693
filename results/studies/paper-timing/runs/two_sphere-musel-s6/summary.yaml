experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.02134827737694626
final_nrmse: 0.24049417930665412
final_rmse_per_effect:
  dx:
    rmse: 0.018571385454653994
    unit: m
  dy:
    rmse: 0.023803393376170916
    unit: m
final: RMSE 21.35 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
