experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.0005178751375361958
final_nrmse: 0.00043627540114159186
final_rmse_per_effect:
  x:
    rmse: 4.222639958142579e-06
    unit: m
  y:
    rmse: 5.51896972212667e-06
    unit: m
  phi:
    rmse: 0.000896959132022965
    unit: rad
final: normalised RMSE 0.000436 (x 0.00 mm, y 0.01 mm, phi 0.000897 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00209 (NLPD -1.02), exact_gp/matern52 1.92e-08 (NLPD -5.9), exact_gp/rbf 4.46e-08
  (NLPD -5.93))'
