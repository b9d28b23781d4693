experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.00017187781361103222
final_nrmse: 0.0001449230399779938
final_rmse_per_effect:
  x:
    rmse: 1.533388634414036e-06
    unit: m
  y:
    rmse: 3.3778540178579964e-06
    unit: m
  phi:
    rmse: 0.0002976779925635351
    unit: rad
final: normalised RMSE 0.000145 (x 0.00 mm, y 0.00 mm, phi 0.000298 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00121 (NLPD -1.02), exact_gp/matern52 2.65e-08 (NLPD -5.91), exact_gp/rbf 4.68e-08
  (NLPD -5.94))'
ended_by: n_iter
