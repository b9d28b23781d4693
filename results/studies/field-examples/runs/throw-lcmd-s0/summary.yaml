experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.004877315806401051
final_nrmse: 0.008903135627487863
final_rmse_per_effect:
  range:
    rmse: 0.008118939101921976
    unit: m
  flight_time:
    rmse: 0.002333971730339577
    unit: s
  drift:
    rmse: 5.678676490057958e-06
    unit: m
final: normalised RMSE 0.0089 (range 8.12 mm, flight_time 0.00233 s, drift 0.01 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00547
  (NLPD -0.946), exact_gp/matern52 2.41e-06 (NLPD -5.14), exact_gp/rbf 6.89e-07 (NLPD
  -5.69))'
