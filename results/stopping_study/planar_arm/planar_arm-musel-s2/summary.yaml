experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.00015317155194460028
final_nrmse: 0.00012921412486202507
final_rmse_per_effect:
  x:
    rmse: 1.7454007575120443e-06
    unit: m
  y:
    rmse: 3.2952569553176076e-06
    unit: m
  phi:
    rmse: 0.0002652747025879895
    unit: rad
final: normalised RMSE 0.000129 (x 0.00 mm, y 0.00 mm, phi 0.000265 rad)
evaluations: 30
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.000906 (NLPD -1.08), exact_gp/matern52 1.84e-08 (NLPD -5.91), exact_gp/rbf 4.4e-08
  (NLPD -5.94))'
ended_by: n_iter
