experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.003039923236106674
final_nrmse: 0.0072127841352078795
final_rmse_per_effect:
  range:
    rmse: 0.0046949191620438355
    unit: m
  flight_time:
    rmse: 0.0023834977447647573
    unit: s
  drift:
    rmse: 8.509220807449002e-06
    unit: m
final: normalised RMSE 0.00721 (range 4.69 mm, flight_time 0.00238 s, drift 0.01 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00886
  (NLPD -0.85), exact_gp/matern52 8.36e-05 (NLPD -2.51), exact_gp/rbf 3.35e-05 (NLPD
  -3.48))'
