experiences: 1001
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.020363354625538267
final_nrmse: 0.4622171086893438
final_rmse_per_effect:
  dx:
    rmse: 0.025129714571671444
    unit: m
  dy:
    rmse: 0.02324015996838725
    unit: m
  turn:
    rmse: 0.008508292719834368
    unit: m
final: RMSE 20.36 mm
evaluations: 20
model: svdkl
model_choice: ''
ended_by: n_iter
