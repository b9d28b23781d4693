experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.001533765547577864
final_nrmse: 0.003817925299405512
final_rmse_per_effect:
  range:
    rmse: 0.0023256429965474936
    unit: m
  flight_time:
    rmse: 0.0012840007906390965
    unit: s
  drift:
    rmse: 6.073471678799941e-06
    unit: m
final: normalised RMSE 0.00382 (range 2.33 mm, flight_time 0.00128 s, drift 0.01 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00868
  (NLPD -0.885), exact_gp/matern52 2.53e-06 (NLPD -4.98), exact_gp/rbf 5.73e-07 (NLPD
  -5.62))'
