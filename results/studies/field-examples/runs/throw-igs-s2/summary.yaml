experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.0025160546818841644
final_nrmse: 0.00500533445249096
final_rmse_per_effect:
  range:
    rmse: 0.004111024285936587
    unit: m
  flight_time:
    rmse: 0.0014460418303632796
    unit: s
  drift:
    rmse: 5.985981361845022e-06
    unit: m
final: normalised RMSE 0.00501 (range 4.11 mm, flight_time 0.00145 s, drift 0.01 mm)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00387 (NLPD -0.955), exact_gp/matern52 3.02e-06 (NLPD -5.01), exact_gp/rbf 5.53e-06
  (NLPD -5.38))'
