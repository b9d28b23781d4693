experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0012173672962979044
final_nrmse: 0.0028073059791552516
final_rmse_per_effect:
  range:
    rmse: 0.001904123870007813
    unit: m
  flight_time:
    rmse: 0.0009056722805560902
    unit: s
  drift:
    rmse: 4.405699241824199e-06
    unit: m
final: normalised RMSE 0.00281 (range 1.90 mm, flight_time 0.000906 s, drift 0.00
  mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00426
  (NLPD -0.941), exact_gp/matern52 7.41e-06 (NLPD -4.94), exact_gp/rbf 3.93e-06 (NLPD
  -5.04))'
ended_by: n_iter
