experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.0034663782551019253
final_nrmse: 0.006732976279867883
final_rmse_per_effect:
  range:
    rmse: 0.00569144659645313
    unit: m
  flight_time:
    rmse: 0.0019117397288070034
    unit: s
  drift:
    rmse: 4.633719183708076e-06
    unit: m
final: normalised RMSE 0.00673 (range 5.69 mm, flight_time 0.00191 s, drift 0.00 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00257
  (NLPD -1.01), exact_gp/matern52 1.66e-06 (NLPD -5.06), exact_gp/rbf 7.67e-07 (NLPD
  -5.58))'
