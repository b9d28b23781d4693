experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.004535589189778238
final_nrmse: 0.00800121226253309
final_rmse_per_effect:
  range:
    rmse: 0.007604141772238048
    unit: m
  flight_time:
    rmse: 0.0019727341985468854
    unit: s
  drift:
    rmse: 7.45552732815127e-06
    unit: m
final: normalised RMSE 0.008 (range 7.60 mm, flight_time 0.00197 s, drift 0.01 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00514
  (NLPD -0.948), exact_gp/matern52 3.15e-06 (NLPD -5.12), exact_gp/rbf 8.62e-07 (NLPD
  -5.59))'
ended_by: n_iter
