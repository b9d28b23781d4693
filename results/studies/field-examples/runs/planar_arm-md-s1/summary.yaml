experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.0002237059060772496
final_nrmse: 0.0001885089472470834
final_rmse_per_effect:
  x:
    rmse: 1.9836117321705223e-06
    unit: m
  y:
    rmse: 3.034241175262285e-06
    unit: m
  phi:
    rmse: 0.00038745303703354296
    unit: rad
final: normalised RMSE 0.000189 (x 0.00 mm, y 0.00 mm, phi 0.000387 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00174 (NLPD -1.07), exact_gp/matern52 1.37e-08 (NLPD -5.92), exact_gp/rbf 3.43e-08
  (NLPD -5.94))'
