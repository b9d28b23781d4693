experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0006281868907574451
final_nrmse: 0.0005291672406258271
final_rmse_per_effect:
  x:
    rmse: 5.527255668745055e-06
    unit: m
  y:
    rmse: 5.240692349203221e-06
    unit: m
  phi:
    rmse: 0.001088024950884396
    unit: rad
final: normalised RMSE 0.000529 (x 0.01 mm, y 0.01 mm, phi 0.00109 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00276 (NLPD -1.03), exact_gp/matern52 2.63e-08 (NLPD -5.91), exact_gp/rbf 4.46e-08
  (NLPD -5.94))'
ended_by: n_iter
