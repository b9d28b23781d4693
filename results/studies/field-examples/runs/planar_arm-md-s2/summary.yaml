experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.00019775284099411445
final_nrmse: 0.00016665485892316617
final_rmse_per_effect:
  x:
    rmse: 2.1779046944614833e-06
    unit: m
  y:
    rmse: 2.334641671264388e-06
    unit: m
  phi:
    rmse: 0.0003425030869103799
    unit: rad
final: normalised RMSE 0.000167 (x 0.00 mm, y 0.00 mm, phi 0.000343 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00137 (NLPD -1.07), exact_gp/matern52 4.41e-08 (NLPD -5.9), exact_gp/rbf 5.2e-08
  (NLPD -5.93))'
