experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0010899696101705578
final_nrmse: 0.0009182853452090233
final_rmse_per_effect:
  x:
    rmse: 7.338002575731247e-06
    unit: m
  y:
    rmse: 1.4324406455034198e-05
    unit: m
  phi:
    rmse: 0.0018878141376692736
    unit: rad
final: normalised RMSE 0.000918 (x 0.01 mm, y 0.01 mm, phi 0.00189 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00107 (NLPD -1.07), exact_gp/matern52 8.07e-09 (NLPD -5.96), exact_gp/rbf 1.55e-08
  (NLPD -5.96))'
ended_by: n_iter
