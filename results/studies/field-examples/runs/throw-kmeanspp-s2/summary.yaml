experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.003829422253624156
final_nrmse: 0.00798484615222445
final_rmse_per_effect:
  range:
    rmse: 0.006171737379897364
    unit: m
  flight_time:
    rmse: 0.0024296194411626702
    unit: s
  drift:
    rmse: 5.610201221693549e-06
    unit: m
final: normalised RMSE 0.00798 (range 6.17 mm, flight_time 0.00243 s, drift 0.01 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00551
  (NLPD -0.936), exact_gp/matern52 1.3e-05 (NLPD -4.67), exact_gp/rbf 5.43e-06 (NLPD
  -5.05))'
ended_by: n_iter
