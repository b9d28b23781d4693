experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.002681994167503578
final_nrmse: 0.005021239896238638
final_rmse_per_effect:
  range:
    rmse: 0.004445692487762535
    unit: m
  flight_time:
    rmse: 0.001347239747273168
    unit: s
  drift:
    rmse: 6.442917719112514e-06
    unit: m
final: normalised RMSE 0.00502 (range 4.45 mm, flight_time 0.00135 s, drift 0.01 mm)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.0059 (NLPD -0.903), exact_gp/matern52 1.31e-06 (NLPD -4.99), exact_gp/rbf 1.33e-06
  (NLPD -5.52))'
ended_by: n_iter
