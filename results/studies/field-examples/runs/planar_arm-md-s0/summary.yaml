experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.00024559333378448085
final_nrmse: 0.00020675571271691132
final_rmse_per_effect:
  x:
    rmse: 2.1149879980430362e-07
    unit: m
  y:
    rmse: 4.1290816909194896e-07
    unit: m
  phi:
    rmse: 0.00042537987913537673
    unit: rad
final: normalised RMSE 0.000207 (x 0.00 mm, y 0.00 mm, phi 0.000425 rad)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00361
  (NLPD -1.01), exact_gp/matern52 1.59e-07 (NLPD -5.88), exact_gp/rbf 7.35e-08 (NLPD
  -5.92))'
