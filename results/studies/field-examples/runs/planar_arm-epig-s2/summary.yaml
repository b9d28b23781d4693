experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.00019355903390628297
final_nrmse: 0.0001630883357097711
final_rmse_per_effect:
  x:
    rmse: 1.3867179741895878e-06
    unit: m
  y:
    rmse: 2.7220826741317583e-06
    unit: m
  phi:
    rmse: 0.0003352401618233949
    unit: rad
final: normalised RMSE 0.000163 (x 0.00 mm, y 0.00 mm, phi 0.000335 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00132 (NLPD -1.04), exact_gp/matern52 1.58e-08 (NLPD -5.9), exact_gp/rbf 4e-08
  (NLPD -5.94))'
ended_by: n_iter
