experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.001695048426465612
final_nrmse: 0.004431118132577542
final_rmse_per_effect:
  range:
    rmse: 0.0025016593467597006
    unit: m
  flight_time:
    rmse: 0.0015366344336637848
    unit: s
  drift:
    rmse: 4.7575455057104455e-06
    unit: m
final: normalised RMSE 0.00443 (range 2.50 mm, flight_time 0.00154 s, drift 0.00 mm)
evaluations: 30
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00307
  (NLPD -1.03), exact_gp/matern52 1.77e-06 (NLPD -5), exact_gp/rbf 7.59e-07 (NLPD
  -5.54))'
ended_by: n_iter
