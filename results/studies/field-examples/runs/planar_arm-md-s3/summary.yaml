experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.00018583805103086613
final_nrmse: 0.00015674354761510928
final_rmse_per_effect:
  x:
    rmse: 2.065137652667004e-06
    unit: m
  y:
    rmse: 3.783592089176914e-06
    unit: m
  phi:
    rmse: 0.00032185208290491245
    unit: rad
final: normalised RMSE 0.000157 (x 0.00 mm, y 0.00 mm, phi 0.000322 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00121 (NLPD -1.08), exact_gp/matern52 9.94e-09 (NLPD -5.91), exact_gp/rbf 3.84e-08
  (NLPD -5.94))'
