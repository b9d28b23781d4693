experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0011581994861186195
final_nrmse: 0.0025788287198500975
final_rmse_per_effect:
  range:
    rmse: 0.0018334754765110216
    unit: m
  flight_time:
    rmse: 0.0008140212021976387
    unit: s
  drift:
    rmse: 3.912587595657987e-06
    unit: m
final: normalised RMSE 0.00258 (range 1.83 mm, flight_time 0.000814 s, drift 0.00
  mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00712
  (NLPD -0.891), exact_gp/matern52 4.98e-06 (NLPD -4.8), exact_gp/rbf 3.99e-06 (NLPD
  -5.24))'
ended_by: n_iter
