experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0014428708278436545
final_nrmse: 0.003434136520039398
final_rmse_per_effect:
  range:
    rmse: 0.002226437801025023
    unit: m
  flight_time:
    rmse: 0.0011351583351056724
    unit: s
  drift:
    rmse: 4.3531521535392555e-06
    unit: m
final: normalised RMSE 0.00343 (range 2.23 mm, flight_time 0.00114 s, drift 0.00 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00323
  (NLPD -0.986), exact_gp/matern52 2.9e-06 (NLPD -4.84), exact_gp/rbf 1.82e-06 (NLPD
  -5.3))'
ended_by: n_iter
