experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0014080268233633943
final_nrmse: 0.0011865335958119439
final_rmse_per_effect:
  x:
    rmse: 8.244727470794009e-06
    unit: m
  y:
    rmse: 2.3324501259026886e-05
    unit: m
  phi:
    rmse: 0.00243864851875837
    unit: rad
final: normalised RMSE 0.00119 (x 0.01 mm, y 0.02 mm, phi 0.00244 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.000805 (NLPD -1.05), exact_gp/matern52 3.27e-09 (NLPD -5.97), exact_gp/rbf 9.93e-09
  (NLPD -5.96))'
ended_by: n_iter
