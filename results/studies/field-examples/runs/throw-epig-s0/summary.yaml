experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0015870375654377115
final_nrmse: 0.003926334584424425
final_rmse_per_effect:
  range:
    rmse: 0.0024065172968382757
    unit: m
  flight_time:
    rmse: 0.0013284283736642601
    unit: s
  drift:
    rmse: 4.154322242384355e-06
    unit: m
final: normalised RMSE 0.00393 (range 2.41 mm, flight_time 0.00133 s, drift 0.00 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00639
  (NLPD -0.868), exact_gp/matern52 1.82e-05 (NLPD -4.22), exact_gp/rbf 7.68e-06 (NLPD
  -4.6))'
ended_by: n_iter
