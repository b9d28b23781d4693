experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0008297220628519686
final_nrmse: 0.001721270704035884
final_rmse_per_effect:
  range:
    rmse: 0.0013464756010166095
    unit: m
  flight_time:
    rmse: 0.0005022993242272486
    unit: s
  drift:
    rmse: 3.866458041973315e-06
    unit: m
final: normalised RMSE 0.00172 (range 1.35 mm, flight_time 0.000502 s, drift 0.00
  mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00378
  (NLPD -0.984), exact_gp/matern52 1.03e-05 (NLPD -4.76), exact_gp/rbf 2.05e-06 (NLPD
  -5.31))'
ended_by: n_iter
