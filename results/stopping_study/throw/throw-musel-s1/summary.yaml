experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0020816819407871515
final_nrmse: 0.0042934220106520555
final_rmse_per_effect:
  range:
    rmse: 0.0033704874651428133
    unit: m
  flight_time:
    rmse: 0.0012806172061069685
    unit: s
  drift:
    rmse: 5.738164866915721e-06
    unit: m
final: normalised RMSE 0.00429 (range 3.37 mm, flight_time 0.00128 s, drift 0.01 mm)
evaluations: 30
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00374
  (NLPD -0.983), exact_gp/matern52 1.35e-06 (NLPD -5.07), exact_gp/rbf 1.02e-06 (NLPD
  -5.53))'
ended_by: n_iter
