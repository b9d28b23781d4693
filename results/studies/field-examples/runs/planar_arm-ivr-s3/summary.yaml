experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.00016372337294938023
final_nrmse: 0.00013802235280542283
final_rmse_per_effect:
  x:
    rmse: 1.963457839064119e-06
    unit: m
  y:
    rmse: 2.3749001875226996e-06
    unit: m
  phi:
    rmse: 0.0002835604578078175
    unit: rad
final: normalised RMSE 0.000138 (x 0.00 mm, y 0.00 mm, phi 0.000284 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00137 (NLPD -1.05), exact_gp/matern52 2.23e-08 (NLPD -5.9), exact_gp/rbf 6.17e-08
  (NLPD -5.93))'
ended_by: n_iter
