experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.00023460720250385032
final_nrmse: 0.00019764078673652354
final_rmse_per_effect:
  x:
    rmse: 1.974397137458736e-06
    unit: m
  y:
    rmse: 2.409594723325524e-06
    unit: m
  phi:
    rmse: 0.00040633965350339677
    unit: rad
final: normalised RMSE 0.000198 (x 0.00 mm, y 0.00 mm, phi 0.000406 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00148 (NLPD -1.07), exact_gp/matern52 1.59e-08 (NLPD -5.91), exact_gp/rbf 3.67e-08
  (NLPD -5.94))'
