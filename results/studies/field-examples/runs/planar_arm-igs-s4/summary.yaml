experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.00020456565080392342
final_nrmse: 0.00017236680519478056
final_rmse_per_effect:
  x:
    rmse: 1.845454040927458e-06
    unit: m
  y:
    rmse: 2.5304411732480156e-06
    unit: m
  phi:
    rmse: 0.0003543042585594334
    unit: rad
final: normalised RMSE 0.000172 (x 0.00 mm, y 0.00 mm, phi 0.000354 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.0017 (NLPD -1.02), exact_gp/matern52 2.23e-08 (NLPD -5.91), exact_gp/rbf 4.6e-08
  (NLPD -5.93))'
