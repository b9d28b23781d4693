experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.00026900022572404333
final_nrmse: 0.0002266348800151592
final_rmse_per_effect:
  x:
    rmse: 2.1952814630967673e-06
    unit: m
  y:
    rmse: 3.2183002229973037e-06
    unit: m
  phi:
    rmse: 0.0004659057711616496
    unit: rad
final: normalised RMSE 0.000227 (x 0.00 mm, y 0.00 mm, phi 0.000466 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00282 (NLPD -1.02), exact_gp/matern52 3.64e-08 (NLPD -5.9), exact_gp/rbf 5.48e-08
  (NLPD -5.93))'
