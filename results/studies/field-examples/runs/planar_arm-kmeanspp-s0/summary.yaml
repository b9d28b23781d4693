experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0003867350497674623
final_nrmse: 0.0003255765958797829
final_rmse_per_effect:
  x:
    rmse: 2.9834748176321966e-07
    unit: m
  y:
    rmse: 5.581713859166119e-07
    unit: m
  phi:
    rmse: 0.0006698444562653397
    unit: rad
final: normalised RMSE 0.000326 (x 0.00 mm, y 0.00 mm, phi 0.00067 rad)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00259
  (NLPD -1), exact_gp/matern52 1.08e-07 (NLPD -5.89), exact_gp/rbf 8.26e-08 (NLPD
  -5.92))'
ended_by: n_iter
