experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0015890771558987676
final_nrmse: 0.0013382703648490324
final_rmse_per_effect:
  x:
    rmse: 7.623569628439567e-06
    unit: m
  y:
    rmse: 1.467259648293386e-05
    unit: m
  phi:
    rmse: 0.002752312703581574
    unit: rad
final: normalised RMSE 0.00134 (x 0.01 mm, y 0.01 mm, phi 0.00275 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00474 (NLPD -0.897), exact_gp/matern52 5.62e-08 (NLPD -5.86), exact_gp/rbf 7.06e-08
  (NLPD -5.89))'
ended_by: n_iter
