experiences: 3001
failed_executions: 0
completed: true
final_rmse: 0.02110463103433739
final_nrmse: 0.23891508482505358
final_rmse_per_effect:
  dx:
    rmse: 0.01851145603242861
    unit: m
  dy:
    rmse: 0.02341232362988554
    unit: m
final: RMSE 21.10 mm
evaluations: 30
