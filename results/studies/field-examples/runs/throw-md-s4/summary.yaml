experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.001531067319965959
final_nrmse: 0.0036403821866257693
final_rmse_per_effect:
  range:
    rmse: 0.002361991322180647
    unit: m
  flight_time:
    rmse: 0.0012056044072276406
    unit: s
  drift:
    rmse: 4.052409139963958e-06
    unit: m
final: normalised RMSE 0.00364 (range 2.36 mm, flight_time 0.00121 s, drift 0.00 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00326
  (NLPD -1.01), exact_gp/matern52 1.23e-05 (NLPD -4.67), exact_gp/rbf 1.8e-06 (NLPD
  -5.43))'
