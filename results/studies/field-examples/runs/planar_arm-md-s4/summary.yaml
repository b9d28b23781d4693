experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.0001899010170013796
final_nrmse: 0.00016004746107876446
final_rmse_per_effect:
  x:
    rmse: 2.0066030895657812e-06
    unit: m
  y:
    rmse: 2.525952043750947e-06
    unit: m
  phi:
    rmse: 0.0003289023896003014
    unit: rad
final: normalised RMSE 0.00016 (x 0.00 mm, y 0.00 mm, phi 0.000329 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00158 (NLPD -1.05), exact_gp/matern52 1.77e-08 (NLPD -5.91), exact_gp/rbf 4.67e-08
  (NLPD -5.93))'
