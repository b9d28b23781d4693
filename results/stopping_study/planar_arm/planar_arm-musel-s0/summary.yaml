experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0001689411111123193
final_nrmse: 0.0001423987068429826
final_rmse_per_effect:
  x:
    rmse: 1.5889740261273905e-06
    unit: m
  y:
    rmse: 2.705460464038577e-06
    unit: m
  phi:
    rmse: 0.00029259776608309357
    unit: rad
final: normalised RMSE 0.000142 (x 0.00 mm, y 0.00 mm, phi 0.000293 rad)
evaluations: 30
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.0022 (NLPD -1.03), exact_gp/matern52 2.46e-08 (NLPD -5.91), exact_gp/rbf 6.02e-08
  (NLPD -5.93))'
ended_by: n_iter
