experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0009311005445411116
final_nrmse: 0.0018703423354775245
final_rmse_per_effect:
  range:
    rmse: 0.001524739386672361
    unit: m
  flight_time:
    rmse: 0.000525351778498923
    unit: s
  drift:
    rmse: 4.4703123239153785e-06
    unit: m
final: normalised RMSE 0.00187 (range 1.52 mm, flight_time 0.000525 s, drift 0.00
  mm)
evaluations: 30
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00382
  (NLPD -1.01), exact_gp/matern52 2.46e-05 (NLPD -4.05), exact_gp/rbf 1.18e-05 (NLPD
  -3.78))'
ended_by: n_iter
