experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.002831014643075591
final_nrmse: 0.00621083409350496
final_rmse_per_effect:
  range:
    rmse: 0.004495234040669257
    unit: m
  flight_time:
    rmse: 0.0019587660047078025
    unit: s
  drift:
    rmse: 6.195670633356151e-06
    unit: m
final: normalised RMSE 0.00621 (range 4.50 mm, flight_time 0.00196 s, drift 0.01 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00466
  (NLPD -0.972), exact_gp/matern52 3.9e-06 (NLPD -5.05), exact_gp/rbf 1.7e-06 (NLPD
  -5.44))'
ended_by: n_iter
