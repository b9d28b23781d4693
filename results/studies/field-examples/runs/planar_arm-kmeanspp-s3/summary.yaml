experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0003623451322038191
final_nrmse: 0.00030504545436119005
final_rmse_per_effect:
  x:
    rmse: 2.68092533838613e-07
    unit: m
  y:
    rmse: 7.326187566231307e-07
    unit: m
  phi:
    rmse: 0.0006275996939861905
    unit: rad
final: normalised RMSE 0.000305 (x 0.00 mm, y 0.00 mm, phi 0.000628 rad)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00231
  (NLPD -1), exact_gp/matern52 1.08e-07 (NLPD -5.89), exact_gp/rbf 7.5e-08 (NLPD -5.92))'
ended_by: n_iter
