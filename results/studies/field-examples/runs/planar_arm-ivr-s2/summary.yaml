experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0001624073651503547
final_nrmse: 0.00013684550417934207
final_rmse_per_effect:
  x:
    rmse: 1.5166631781495763e-06
    unit: m
  y:
    rmse: 1.959893142694197e-06
    unit: m
  phi:
    rmse: 0.00028128689147721616
    unit: rad
final: normalised RMSE 0.000137 (x 0.00 mm, y 0.00 mm, phi 0.000281 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00153 (NLPD -1.04), exact_gp/matern52 2.91e-08 (NLPD -5.9), exact_gp/rbf 4.57e-08
  (NLPD -5.93))'
ended_by: n_iter
