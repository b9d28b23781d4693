experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0017712515701094236
final_nrmse: 0.004081820440209747
final_rmse_per_effect:
  range:
    rmse: 0.0027658505041817747
    unit: m
  flight_time:
    rmse: 0.0013274210165768758
    unit: s
  drift:
    rmse: 4.5614814180518024e-06
    unit: m
final: normalised RMSE 0.00408 (range 2.77 mm, flight_time 0.00133 s, drift 0.00 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00297
  (NLPD -0.971), exact_gp/matern52 9.77e-06 (NLPD -4.79), exact_gp/rbf 2.87e-06 (NLPD
  -5.22))'
ended_by: n_iter
