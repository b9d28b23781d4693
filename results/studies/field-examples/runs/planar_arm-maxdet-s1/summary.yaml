experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0013281184304977424
final_nrmse: 0.0011181236743275334
final_rmse_per_effect:
  x:
    rmse: 1.5259028303878237e-06
    unit: m
  y:
    rmse: 4.434633181482453e-06
    unit: m
  phi:
    rmse: 0.0023003638194712714
    unit: rad
final: normalised RMSE 0.00112 (x 0.00 mm, y 0.00 mm, phi 0.0023 rad)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00121
  (NLPD -1.03), exact_gp/matern52 5.48e-09 (NLPD -5.97), exact_gp/rbf 4.35e-09 (NLPD
  -5.95))'
ended_by: n_iter
