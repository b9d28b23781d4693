experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.00016891217800295185
final_nrmse: 0.00014238276341027665
final_rmse_per_effect:
  x:
    rmse: 1.7220640189411253e-06
    unit: m
  y:
    rmse: 2.6643383367420582e-06
    unit: m
  phi:
    rmse: 0.00029254727383765626
    unit: rad
final: normalised RMSE 0.000142 (x 0.00 mm, y 0.00 mm, phi 0.000293 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00194 (NLPD -1.02), exact_gp/matern52 1.85e-08 (NLPD -5.9), exact_gp/rbf 4.46e-08
  (NLPD -5.93))'
ended_by: n_iter
