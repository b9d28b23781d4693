experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.0001744054702354112
final_nrmse: 0.0001469625613787855
final_rmse_per_effect:
  x:
    rmse: 1.607988052655031e-06
    unit: m
  y:
    rmse: 2.250126516241136e-06
    unit: m
  phi:
    rmse: 0.00030206647521561884
    unit: rad
final: normalised RMSE 0.000147 (x 0.00 mm, y 0.00 mm, phi 0.000302 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00126 (NLPD -1.07), exact_gp/matern52 1.44e-08 (NLPD -5.92), exact_gp/rbf 3.26e-08
  (NLPD -5.94))'
