experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0001846859338771145
final_nrmse: 0.00015563679566421893
final_rmse_per_effect:
  x:
    rmse: 1.713854932357297e-06
    unit: m
  y:
    rmse: 2.5400371290120246e-06
    unit: m
  phi:
    rmse: 0.0003198707448780519
    unit: rad
final: normalised RMSE 0.000156 (x 0.00 mm, y 0.00 mm, phi 0.00032 rad)
evaluations: 30
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00144 (NLPD -1.07), exact_gp/matern52 9.38e-09 (NLPD -5.92), exact_gp/rbf 3.2e-08
  (NLPD -5.94))'
ended_by: n_iter
