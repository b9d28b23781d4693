experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0003754798168697013
final_nrmse: 0.0003163461404943194
final_rmse_per_effect:
  x:
    rmse: 3.3178892365580193e-06
    unit: m
  y:
    rmse: 4.1822707496511424e-06
    unit: m
  phi:
    rmse: 0.0006503282085623413
    unit: rad
final: normalised RMSE 0.000316 (x 0.00 mm, y 0.00 mm, phi 0.00065 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00143 (NLPD -1.04), exact_gp/matern52 5.07e-08 (NLPD -5.9), exact_gp/rbf 1.05e-07
  (NLPD -5.92))'
ended_by: n_iter
