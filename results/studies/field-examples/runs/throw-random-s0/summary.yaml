experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.002155083004144638
final_nrmse: 0.0038269158901684986
final_rmse_per_effect:
  range:
    rmse: 0.00361335904051108
    unit: m
  flight_time:
    rmse: 0.0009363483266532759
    unit: s
  drift:
    rmse: 6.043160571556189e-06
    unit: m
final: normalised RMSE 0.00383 (range 3.61 mm, flight_time 0.000936 s, drift 0.01
  mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00854
  (NLPD -0.835), exact_gp/matern52 5.21e-05 (NLPD -3.92), exact_gp/rbf 2.19e-05 (NLPD
  -4.61))'
