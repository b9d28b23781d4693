experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.0002270596471520721
final_nrmse: 0.0001913641507334082
final_rmse_per_effect:
  x:
    rmse: 2.1359515555156424e-06
    unit: m
  y:
    rmse: 3.349322002390769e-06
    unit: m
  phi:
    rmse: 0.00039325878228915274
    unit: rad
final: normalised RMSE 0.000191 (x 0.00 mm, y 0.00 mm, phi 0.000393 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00151 (NLPD -1.05), exact_gp/matern52 4.79e-08 (NLPD -5.9), exact_gp/rbf 5.59e-08
  (NLPD -5.93))'
