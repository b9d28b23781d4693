experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.001820325668335826
final_nrmse: 0.004059780874831949
final_rmse_per_effect:
  range:
    rmse: 0.002875277848547327
    unit: m
  flight_time:
    rmse: 0.0012936440472491944
    unit: s
  drift:
    rmse: 4.357645762060852e-06
    unit: m
final: normalised RMSE 0.00406 (range 2.88 mm, flight_time 0.00129 s, drift 0.00 mm)
evaluations: 30
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.0026
  (NLPD -1.02), exact_gp/matern52 1.41e-06 (NLPD -5.1), exact_gp/rbf 3.9e-07 (NLPD
  -5.72))'
ended_by: n_iter
