experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.019090970162792875
final_nrmse: 0.40394666380969135
final_rmse_per_effect:
  dx:
    rmse: 0.019572075983313512
    unit: m
  dy:
    rmse: 0.02541178785636185
    unit: m
  turn:
    rmse: 0.00803556500294829
    unit: m
final: RMSE 19.09 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
