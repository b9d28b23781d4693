experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.0029266528981994827
final_nrmse: 0.006016299798672162
final_rmse_per_effect:
  range:
    rmse: 0.004747554884122151
    unit: m
  flight_time:
    rmse: 0.0017766594878493077
    unit: s
  drift:
    rmse: 9.75941090696303e-06
    unit: m
final: normalised RMSE 0.00602 (range 4.75 mm, flight_time 0.00178 s, drift 0.01 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00347
  (NLPD -0.994), exact_gp/matern52 4.32e-06 (NLPD -5.01), exact_gp/rbf 8.26e-07 (NLPD
  -5.57))'
