experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0001860490891057419
final_nrmse: 0.00015681514437668965
final_rmse_per_effect:
  x:
    rmse: 2.192359421624783e-06
    unit: m
  y:
    rmse: 2.34280370448645e-06
    unit: m
  phi:
    rmse: 0.00032223050057714523
    unit: rad
final: normalised RMSE 0.000157 (x 0.00 mm, y 0.00 mm, phi 0.000322 rad)
evaluations: 30
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00181 (NLPD -1.06), exact_gp/matern52 2.02e-08 (NLPD -5.91), exact_gp/rbf 3.78e-08
  (NLPD -5.94))'
ended_by: n_iter
