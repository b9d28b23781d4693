experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.0013789473439232956
final_nrmse: 0.0028300480580483105
final_rmse_per_effect:
  range:
    rmse: 0.0022379809009365264
    unit: m
  flight_time:
    rmse: 0.0008342106797222071
    unit: s
  drift:
    rmse: 4.621776722695652e-06
    unit: m
final: normalised RMSE 0.00283 (range 2.24 mm, flight_time 0.000834 s, drift 0.00
  mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00376
  (NLPD -0.972), exact_gp/matern52 7.2e-06 (NLPD -4.82), exact_gp/rbf 4.45e-06 (NLPD
  -5.26))'
