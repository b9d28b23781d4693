experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0019090625164967514
final_nrmse: 0.004576155163305097
final_rmse_per_effect:
  range:
    rmse: 0.002934455953156496
    unit: m
  flight_time:
    rmse: 0.0015239767178411277
    unit: s
  drift:
    rmse: 4.722090777886412e-06
    unit: m
final: normalised RMSE 0.00458 (range 2.93 mm, flight_time 0.00152 s, drift 0.00 mm)
evaluations: 30
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.0039
  (NLPD -0.993), exact_gp/matern52 8.26e-07 (NLPD -5.14), exact_gp/rbf 2.68e-07 (NLPD
  -5.77))'
ended_by: n_iter
