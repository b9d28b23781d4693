experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0025244229631581684
final_nrmse: 0.004690794409236699
final_rmse_per_effect:
  range:
    rmse: 0.004189034185606417
    unit: m
  flight_time:
    rmse: 0.0012530375452007153
    unit: s
  drift:
    rmse: 4.836620616197152e-06
    unit: m
final: normalised RMSE 0.00469 (range 4.19 mm, flight_time 0.00125 s, drift 0.00 mm)
evaluations: 30
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00323
  (NLPD -0.999), exact_gp/matern52 1.11e-06 (NLPD -5.1), exact_gp/rbf 4.11e-07 (NLPD
  -5.7))'
ended_by: n_iter
