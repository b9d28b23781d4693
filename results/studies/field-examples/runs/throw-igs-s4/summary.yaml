experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.002608086277406058
final_nrmse: 0.006227991331994095
final_rmse_per_effect:
  range:
    rmse: 0.0040133012483017485
    unit: m
  flight_time:
    rmse: 0.0020735777284014998
    unit: s
  drift:
    rmse: 5.530446478399419e-06
    unit: m
final: normalised RMSE 0.00623 (range 4.01 mm, flight_time 0.00207 s, drift 0.01 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00417
  (NLPD -0.949), exact_gp/matern52 2.12e-05 (NLPD -4.63), exact_gp/rbf 4.49e-06 (NLPD
  -5.3))'
