experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.0005689534952961832
final_nrmse: 0.00047988578547422477
final_rmse_per_effect:
  x:
    rmse: 8.393552022219928e-06
    unit: m
  y:
    rmse: 9.01744435595062e-06
    unit: m
  phi:
    rmse: 0.0009853793550764953
    unit: rad
final: normalised RMSE 0.00048 (x 0.01 mm, y 0.01 mm, phi 0.000985 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00114 (NLPD -1.09), exact_gp/matern52 5.03e-09 (NLPD -5.92), exact_gp/rbf 2.27e-08
  (NLPD -5.95))'
