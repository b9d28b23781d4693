experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.00014058803012206245
final_nrmse: 0.00011850526839051256
final_rmse_per_effect:
  x:
    rmse: 1.5295913729655699e-06
    unit: m
  y:
    rmse: 2.0733827239375194e-06
    unit: m
  phi:
    rmse: 0.0002434919794882732
    unit: rad
final: normalised RMSE 0.000119 (x 0.00 mm, y 0.00 mm, phi 0.000243 rad)
evaluations: 30
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00158 (NLPD -1.05), exact_gp/matern52 2.37e-08 (NLPD -5.9), exact_gp/rbf 3.17e-08
  (NLPD -5.94))'
ended_by: n_iter
