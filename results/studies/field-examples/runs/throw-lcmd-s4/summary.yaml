experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.0019578928842392267
final_nrmse: 0.004228802039828517
final_rmse_per_effect:
  range:
    rmse: 0.0031264162942829703
    unit: m
  flight_time:
    rmse: 0.0013135936080884022
    unit: s
  drift:
    rmse: 5.160047967755406e-06
    unit: m
final: normalised RMSE 0.00423 (range 3.13 mm, flight_time 0.00131 s, drift 0.01 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00529
  (NLPD -0.923), exact_gp/matern52 7.09e-06 (NLPD -4.86), exact_gp/rbf 2.38e-06 (NLPD
  -5.42))'
