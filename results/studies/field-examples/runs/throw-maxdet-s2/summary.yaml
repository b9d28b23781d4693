experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.000997884907153964
final_nrmse: 0.0023247036916378993
final_rmse_per_effect:
  range:
    rmse: 0.0015578100948824252
    unit: m
  flight_time:
    rmse: 0.0007486862578694142
    unit: s
  drift:
    rmse: 4.411273844786821e-06
    unit: m
final: normalised RMSE 0.00232 (range 1.56 mm, flight_time 0.000749 s, drift 0.00
  mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00472
  (NLPD -0.932), exact_gp/matern52 4.73e-06 (NLPD -4.92), exact_gp/rbf 2.18e-06 (NLPD
  -5.26))'
ended_by: n_iter
