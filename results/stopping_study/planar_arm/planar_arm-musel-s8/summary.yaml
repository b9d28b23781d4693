experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.00016258923518251112
final_nrmse: 0.00013700573895493047
final_rmse_per_effect:
  x:
    rmse: 1.5045455901275618e-06
    unit: m
  y:
    rmse: 2.09240431626373e-06
    unit: m
  phi:
    rmse: 0.00028160102339737033
    unit: rad
final: normalised RMSE 0.000137 (x 0.00 mm, y 0.00 mm, phi 0.000282 rad)
evaluations: 30
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00139 (NLPD -1.08), exact_gp/matern52 2.36e-08 (NLPD -5.91), exact_gp/rbf 4.66e-08
  (NLPD -5.94))'
ended_by: n_iter
