experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.004113203582607356
final_nrmse: 0.008897187761381606
final_rmse_per_effect:
  range:
    rmse: 0.006559449823575661
    unit: m
  flight_time:
    rmse: 0.0027800866522867357
    unit: s
  drift:
    rmse: 8.206929528534314e-06
    unit: m
final: normalised RMSE 0.0089 (range 6.56 mm, flight_time 0.00278 s, drift 0.01 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.0028
  (NLPD -1.03), exact_gp/matern52 1.19e-05 (NLPD -4.73), exact_gp/rbf 5.74e-06 (NLPD
  -5.06))'
