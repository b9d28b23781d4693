experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0002005935908106635
final_nrmse: 0.00016907737506858788
final_rmse_per_effect:
  x:
    rmse: 2.5171340420935603e-06
    unit: m
  y:
    rmse: 2.3007506526729285e-06
    unit: m
  phi:
    rmse: 0.0003474215546070741
    unit: rad
final: normalised RMSE 0.000169 (x 0.00 mm, y 0.00 mm, phi 0.000347 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.0018 (NLPD -1.03), exact_gp/matern52 2.07e-08 (NLPD -5.91), exact_gp/rbf 4.75e-08
  (NLPD -5.94))'
ended_by: n_iter
