experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.0015301466086412503
final_nrmse: 0.0037174831983057014
final_rmse_per_effect:
  range:
    rmse: 0.0023414402340515296
    unit: m
  flight_time:
    rmse: 0.0012416440818222808
    unit: s
  drift:
    rmse: 4.851417254525602e-06
    unit: m
final: normalised RMSE 0.00372 (range 2.34 mm, flight_time 0.00124 s, drift 0.00 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00543
  (NLPD -0.935), exact_gp/matern52 1.69e-06 (NLPD -5.02), exact_gp/rbf 7.92e-07 (NLPD
  -5.62))'
