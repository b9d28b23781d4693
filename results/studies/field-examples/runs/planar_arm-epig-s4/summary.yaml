experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0001786402751296396
final_nrmse: 0.00015066019925304356
final_rmse_per_effect:
  x:
    rmse: 1.5268974648225633e-06
    unit: m
  y:
    rmse: 3.9002673684546474e-06
    unit: m
  phi:
    rmse: 0.0003093856819469295
    unit: rad
final: normalised RMSE 0.000151 (x 0.00 mm, y 0.00 mm, phi 0.000309 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00177 (NLPD -0.983), exact_gp/matern52 1.61e-08 (NLPD -5.91), exact_gp/rbf 4.07e-08
  (NLPD -5.94))'
ended_by: n_iter
