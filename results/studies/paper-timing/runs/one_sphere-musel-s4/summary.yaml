experiences: 3001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.024088636371982938
final_nrmse: 0.21609479472355242
final_rmse_per_effect:
  dx:
    rmse: 0.019511363910053793
    unit: m
  dy:
    rmse: 0.027925462984392774
    unit: m
final: RMSE 24.09 mm
evaluations: 30
model: svdkl
model_choice: ''
ended_by: n_iter
