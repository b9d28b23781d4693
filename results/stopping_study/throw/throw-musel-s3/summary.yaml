experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0022952816551085956
final_nrmse: 0.00503115197284969
final_rmse_per_effect:
  range:
    rmse: 0.0036464670438027553
    unit: m
  flight_time:
    rmse: 0.001583730459730875
    unit: s
  drift:
    rmse: 5.4367467466833615e-06
    unit: m
final: normalised RMSE 0.00503 (range 3.65 mm, flight_time 0.00158 s, drift 0.01 mm)
evaluations: 30
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00351
  (NLPD -0.994), exact_gp/matern52 9.59e-07 (NLPD -5.14), exact_gp/rbf 3.06e-07 (NLPD
  -5.75))'
ended_by: n_iter
