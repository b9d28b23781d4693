experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0013162434836574998
final_nrmse: 0.003338472990261887
final_rmse_per_effect:
  range:
    rmse: 0.001974651132711095
    unit: m
  flight_time:
    rmse: 0.0011393970913888473
    unit: s
  drift:
    rmse: 4.230488141650834e-06
    unit: m
final: normalised RMSE 0.00334 (range 1.97 mm, flight_time 0.00114 s, drift 0.00 mm)
evaluations: 30
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00339
  (NLPD -0.99), exact_gp/matern52 1.89e-06 (NLPD -5.01), exact_gp/rbf 8.2e-07 (NLPD
  -5.58))'
ended_by: n_iter
