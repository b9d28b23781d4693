experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0003710319205745747
final_nrmse: 0.00031235678369742175
final_rmse_per_effect:
  x:
    rmse: 3.3744730773974015e-07
    unit: m
  y:
    rmse: 4.819690919216256e-07
    unit: m
  phi:
    rmse: 0.0006426458683372059
    unit: rad
final: normalised RMSE 0.000312 (x 0.00 mm, y 0.00 mm, phi 0.000643 rad)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00228
  (NLPD -0.993), exact_gp/matern52 7.4e-08 (NLPD -5.89), exact_gp/rbf 4.83e-08 (NLPD
  -5.93))'
ended_by: n_iter
