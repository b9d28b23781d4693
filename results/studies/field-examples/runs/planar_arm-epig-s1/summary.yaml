experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0001702621417915119
final_nrmse: 0.0001434517571887785
final_rmse_per_effect:
  x:
    rmse: 1.5891393148571082e-06
    unit: m
  y:
    rmse: 1.8425624794594719e-06
    unit: m
  phi:
    rmse: 0.00029489264212937874
    unit: rad
final: normalised RMSE 0.000143 (x 0.00 mm, y 0.00 mm, phi 0.000295 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00225 (NLPD -1.03), exact_gp/matern52 1.76e-08 (NLPD -5.9), exact_gp/rbf 5.1e-08
  (NLPD -5.93))'
ended_by: n_iter
