experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.001683908281981187
final_nrmse: 0.003623975180838757
final_rmse_per_effect:
  range:
    rmse: 0.0026942126601516778
    unit: m
  flight_time:
    rmse: 0.0011170637093719123
    unit: s
  drift:
    rmse: 5.302589667934744e-06
    unit: m
final: normalised RMSE 0.00362 (range 2.69 mm, flight_time 0.00112 s, drift 0.01 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00495
  (NLPD -0.912), exact_gp/matern52 3.17e-06 (NLPD -5.02), exact_gp/rbf 1.3e-06 (NLPD
  -5.52))'
