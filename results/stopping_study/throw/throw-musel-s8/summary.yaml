experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0019654314065294647
final_nrmse: 0.003984493844812859
final_rmse_per_effect:
  range:
    rmse: 0.0031942141627240893
    unit: m
  flight_time:
    rmse: 0.001177175323278179
    unit: s
  drift:
    rmse: 3.9977787494480296e-06
    unit: m
final: normalised RMSE 0.00398 (range 3.19 mm, flight_time 0.00118 s, drift 0.00 mm)
evaluations: 30
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00252
  (NLPD -1.03), exact_gp/matern52 2.12e-06 (NLPD -5.04), exact_gp/rbf 1.12e-06 (NLPD
  -5.49))'
ended_by: n_iter
