experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0001591718252268667
final_nrmse: 0.00013432422550342454
final_rmse_per_effect:
  x:
    rmse: 1.6275678932339613e-06
    unit: m
  y:
    rmse: 3.993180182937966e-06
    unit: m
  phi:
    rmse: 0.0002756599633115702
    unit: rad
final: normalised RMSE 0.000134 (x 0.00 mm, y 0.00 mm, phi 0.000276 rad)
evaluations: 30
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00147 (NLPD -1.04), exact_gp/matern52 2.07e-08 (NLPD -5.91), exact_gp/rbf 3.01e-08
  (NLPD -5.94))'
ended_by: n_iter
