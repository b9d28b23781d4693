experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0019017360070176781
final_nrmse: 0.003458644412118481
final_rmse_per_effect:
  range:
    rmse: 0.0031853870346072615
    unit: m
  flight_time:
    rmse: 0.0008384679459177824
    unit: s
  drift:
    rmse: 8.970205516542687e-06
    unit: m
final: normalised RMSE 0.00346 (range 3.19 mm, flight_time 0.000838 s, drift 0.01
  mm)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00368 (NLPD -0.967), exact_gp/matern52 8.21e-06 (NLPD -4.36), exact_gp/rbf 1.25e-05
  (NLPD -4.53))'
ended_by: n_iter
