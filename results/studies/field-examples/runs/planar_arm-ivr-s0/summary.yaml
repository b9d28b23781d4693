experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0001420474324383548
final_nrmse: 0.00011974794460297249
final_rmse_per_effect:
  x:
    rmse: 1.5798500021430952e-06
    unit: m
  y:
    rmse: 2.2150969313569212e-06
    unit: m
  phi:
    rmse: 0.000246018325753474
    unit: rad
final: normalised RMSE 0.00012 (x 0.00 mm, y 0.00 mm, phi 0.000246 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00228 (NLPD -1.01), exact_gp/matern52 5.53e-08 (NLPD -5.89), exact_gp/rbf 7.59e-08
  (NLPD -5.92))'
ended_by: n_iter
