experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0018237949709827529
final_nrmse: 0.0038859313747797272
final_rmse_per_effect:
  range:
    rmse: 0.0029261750187583183
    unit: m
  flight_time:
    rmse: 0.0011900228768598265
    unit: s
  drift:
    rmse: 5.440651701240032e-06
    unit: m
final: normalised RMSE 0.00389 (range 2.93 mm, flight_time 0.00119 s, drift 0.01 mm)
evaluations: 30
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00412
  (NLPD -0.98), exact_gp/matern52 9e-07 (NLPD -5.13), exact_gp/rbf 5.14e-07 (NLPD
  -5.66))'
ended_by: n_iter
