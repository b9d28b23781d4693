experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.00020262005667487303
final_nrmse: 0.00017082846871790166
final_rmse_per_effect:
  x:
    rmse: 1.687049481129394e-06
    unit: m
  y:
    rmse: 3.916791618201777e-06
    unit: m
  phi:
    rmse: 0.00035092232004854586
    unit: rad
final: normalised RMSE 0.000171 (x 0.00 mm, y 0.00 mm, phi 0.000351 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00136 (NLPD -1.04), exact_gp/matern52 4.92e-08 (NLPD -5.9), exact_gp/rbf 5.03e-08
  (NLPD -5.93))'
