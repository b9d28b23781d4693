experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0015813177350502165
final_nrmse: 0.001332266588657468
final_rmse_per_effect:
  x:
    rmse: 1.0311336336390728e-05
    unit: m
  y:
    rmse: 2.1477979442490197e-05
    unit: m
  phi:
    rmse: 0.002738819035696787
    unit: rad
final: normalised RMSE 0.00133 (x 0.01 mm, y 0.02 mm, phi 0.00274 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.000815 (NLPD -1.06), exact_gp/matern52 2.03e-09 (NLPD -5.97), exact_gp/rbf 1.52e-08
  (NLPD -5.96))'
ended_by: n_iter
