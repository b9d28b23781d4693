experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.001524214808644474
final_nrmse: 0.003842674943092525
final_rmse_per_effect:
  range:
    rmse: 0.0022935682576938825
    unit: m
  flight_time:
    rmse: 0.0013073685216583259
    unit: s
  drift:
    rmse: 4.954245583272711e-06
    unit: m
final: normalised RMSE 0.00384 (range 2.29 mm, flight_time 0.00131 s, drift 0.00 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00364
  (NLPD -0.99), exact_gp/matern52 1.12e-05 (NLPD -4.67), exact_gp/rbf 3.27e-06 (NLPD
  -5.2))'
