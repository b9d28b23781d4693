experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.0004742510372047066
final_nrmse: 0.00039925584202448806
final_rmse_per_effect:
  x:
    rmse: 3.901795323015628e-07
    unit: m
  y:
    rmse: 1.0088262784881557e-06
    unit: m
  phi:
    rmse: 0.0008214261798230515
    unit: rad
final: normalised RMSE 0.000399 (x 0.00 mm, y 0.00 mm, phi 0.000821 rad)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00414
  (NLPD -0.977), exact_gp/matern52 1.28e-07 (NLPD -5.88), exact_gp/rbf 7.74e-08 (NLPD
  -5.92))'
