experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.0005853148603534149
final_nrmse: 0.0004928718605060501
final_rmse_per_effect:
  x:
    rmse: 2.9528577826798482e-06
    unit: m
  y:
    rmse: 3.6463891889356602e-06
    unit: m
  phi:
    rmse: 0.001013784218524046
    unit: rad
final: normalised RMSE 0.000493 (x 0.00 mm, y 0.00 mm, phi 0.00101 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00201 (NLPD -1.02), exact_gp/matern52 7.75e-08 (NLPD -5.89), exact_gp/rbf 7.98e-08
  (NLPD -5.92))'
