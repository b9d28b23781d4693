experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0001780259952323005
final_nrmse: 0.00015006899611833644
final_rmse_per_effect:
  x:
    rmse: 1.6418521999699667e-06
    unit: m
  y:
    rmse: 3.0374863295230746e-06
    unit: m
  phi:
    rmse: 0.00030833073627762844
    unit: rad
final: normalised RMSE 0.00015 (x 0.00 mm, y 0.00 mm, phi 0.000308 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00222 (NLPD -1.03), exact_gp/matern52 2.44e-08 (NLPD -5.91), exact_gp/rbf 6.29e-08
  (NLPD -5.93))'
ended_by: n_iter
