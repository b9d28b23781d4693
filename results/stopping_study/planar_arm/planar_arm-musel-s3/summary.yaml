experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.00016482890899404255
final_nrmse: 0.00013904649476467046
final_rmse_per_effect:
  x:
    rmse: 2.6326480434367402e-06
    unit: m
  y:
    rmse: 2.5279469456961327e-06
    unit: m
  phi:
    rmse: 0.00028546871346790036
    unit: rad
final: normalised RMSE 0.000139 (x 0.00 mm, y 0.00 mm, phi 0.000285 rad)
evaluations: 30
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00104 (NLPD -1.09), exact_gp/matern52 6.65e-09 (NLPD -5.93), exact_gp/rbf 3.14e-08
  (NLPD -5.95))'
ended_by: n_iter
