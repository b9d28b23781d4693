experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.00017620235171873867
final_nrmse: 0.0001485407070566726
final_rmse_per_effect:
  x:
    rmse: 1.7159195779907716e-06
    unit: m
  y:
    rmse: 3.0212308111110935e-06
    unit: m
  phi:
    rmse: 0.000305171646844903
    unit: rad
final: normalised RMSE 0.000149 (x 0.00 mm, y 0.00 mm, phi 0.000305 rad)
evaluations: 30
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00121 (NLPD -1.07), exact_gp/matern52 7.88e-09 (NLPD -5.92), exact_gp/rbf 3.62e-08
  (NLPD -5.94))'
ended_by: n_iter
