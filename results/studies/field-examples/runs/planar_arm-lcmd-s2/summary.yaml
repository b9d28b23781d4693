experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.0003402877942585046
final_nrmse: 0.0002866817063283014
final_rmse_per_effect:
  x:
    rmse: 3.032594813635809e-06
    unit: m
  y:
    rmse: 3.476554811777344e-06
    unit: m
  phi:
    rmse: 0.0005893776935881542
    unit: rad
final: normalised RMSE 0.000287 (x 0.00 mm, y 0.00 mm, phi 0.000589 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00118 (NLPD -1.08), exact_gp/matern52 1.15e-08 (NLPD -5.92), exact_gp/rbf 4.48e-08
  (NLPD -5.94))'
