experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.0003192291844999595
final_nrmse: 0.0002690942965948742
final_rmse_per_effect:
  x:
    rmse: 4.329742834949194e-06
    unit: m
  y:
    rmse: 3.351257645204737e-06
    unit: m
  phi:
    rmse: 0.0005528940577621597
    unit: rad
final: normalised RMSE 0.000269 (x 0.00 mm, y 0.00 mm, phi 0.000553 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00174 (NLPD -1.06), exact_gp/matern52 1.51e-08 (NLPD -5.92), exact_gp/rbf 3.5e-08
  (NLPD -5.94))'
