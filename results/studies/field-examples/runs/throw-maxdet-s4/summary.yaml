experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.004329176021397325
final_nrmse: 0.006690489562238747
final_rmse_per_effect:
  range:
    rmse: 0.007422028770494551
    unit: m
  flight_time:
    rmse: 0.001067090650656049
    unit: s
  drift:
    rmse: 1.0077001453547328e-05
    unit: m
final: normalised RMSE 0.00669 (range 7.42 mm, flight_time 0.00107 s, drift 0.01 mm)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00595 (NLPD -0.9), exact_gp/matern52 2.34e-05 (NLPD -4.8), exact_gp/rbf 2.39e-05
  (NLPD -4.82))'
ended_by: n_iter
