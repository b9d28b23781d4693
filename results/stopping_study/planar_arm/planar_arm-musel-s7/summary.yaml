experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.000158895661020224
final_nrmse: 0.0001340335442689226
final_rmse_per_effect:
  x:
    rmse: 2.610238407763757e-06
    unit: m
  y:
    rmse: 2.186297500661047e-06
    unit: m
  phi:
    rmse: 0.0002751942950568835
    unit: rad
final: normalised RMSE 0.000134 (x 0.00 mm, y 0.00 mm, phi 0.000275 rad)
evaluations: 30
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00187 (NLPD -1.01), exact_gp/matern52 3.79e-08 (NLPD -5.9), exact_gp/rbf 4.52e-08
  (NLPD -5.94))'
ended_by: n_iter
