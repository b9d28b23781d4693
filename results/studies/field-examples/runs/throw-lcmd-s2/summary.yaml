experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.0014771316748791712
final_nrmse: 0.003528503520434687
final_rmse_per_effect:
  range:
    rmse: 0.0022809871707071398
    unit: m
  flight_time:
    rmse: 0.0011587992270261742
    unit: s
  drift:
    rmse: 5.9860928005547645e-06
    unit: m
final: normalised RMSE 0.00353 (range 2.28 mm, flight_time 0.00116 s, drift 0.01 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.0025
  (NLPD -1.02), exact_gp/matern52 1.05e-05 (NLPD -4.76), exact_gp/rbf 2.37e-06 (NLPD
  -5.25))'
