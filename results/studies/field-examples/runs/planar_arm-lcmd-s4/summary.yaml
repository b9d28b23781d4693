experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.00028654711832013305
final_nrmse: 0.00024139223744909006
final_rmse_per_effect:
  x:
    rmse: 2.3985509265723133e-06
    unit: m
  y:
    rmse: 2.874987259945888e-06
    unit: m
  phi:
    rmse: 0.0004963000447858382
    unit: rad
final: normalised RMSE 0.000241 (x 0.00 mm, y 0.00 mm, phi 0.000496 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.0026 (NLPD -1), exact_gp/matern52 4.49e-08 (NLPD -5.89), exact_gp/rbf 4.64e-08
  (NLPD -5.93))'
