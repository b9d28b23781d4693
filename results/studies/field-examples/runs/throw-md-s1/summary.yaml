experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.001377802486664943
final_nrmse: 0.002561209904044098
final_rmse_per_effect:
  range:
    rmse: 0.002292920480237621
    unit: m
  flight_time:
    rmse: 0.0006614426564926712
    unit: s
  drift:
    rmse: 5.325435108532822e-06
    unit: m
final: normalised RMSE 0.00256 (range 2.29 mm, flight_time 0.000661 s, drift 0.01
  mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00835
  (NLPD -0.862), exact_gp/matern52 3.84e-06 (NLPD -4.8), exact_gp/rbf 2.41e-06 (NLPD
  -5.28))'
