experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.00023746609858960678
final_nrmse: 0.00020008361304980256
final_rmse_per_effect:
  x:
    rmse: 2.0889910594111787e-06
    unit: m
  y:
    rmse: 2.923942519468177e-06
    unit: m
  phi:
    rmse: 0.00041128764947978076
    unit: rad
final: normalised RMSE 0.0002 (x 0.00 mm, y 0.00 mm, phi 0.000411 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00154 (NLPD -1.06), exact_gp/matern52 2.57e-08 (NLPD -5.92), exact_gp/rbf 4.43e-08
  (NLPD -5.94))'
