experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.001910166223727407
final_nrmse: 0.003901190084457536
final_rmse_per_effect:
  range:
    rmse: 0.003098681962548983
    unit: m
  flight_time:
    rmse: 0.0011594645155438548
    unit: s
  drift:
    rmse: 4.1399245523994125e-06
    unit: m
final: normalised RMSE 0.0039 (range 3.10 mm, flight_time 0.00116 s, drift 0.00 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00694
  (NLPD -0.868), exact_gp/matern52 4.92e-06 (NLPD -4.55), exact_gp/rbf 2.3e-06 (NLPD
  -5.16))'
ended_by: n_iter
