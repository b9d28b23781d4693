experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.002725021161372995
final_nrmse: 0.006125777929164346
final_rmse_per_effect:
  range:
    rmse: 0.004289980761075044
    unit: m
  flight_time:
    rmse: 0.0019680595290834917
    unit: s
  drift:
    rmse: 5.267768175789627e-06
    unit: m
final: normalised RMSE 0.00613 (range 4.29 mm, flight_time 0.00197 s, drift 0.01 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00404
  (NLPD -0.993), exact_gp/matern52 4.38e-05 (NLPD -4.22), exact_gp/rbf 7.6e-06 (NLPD
  -5.04))'
