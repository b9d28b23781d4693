experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0036390939415574877
final_nrmse: 0.006635026677392019
final_rmse_per_effect:
  range:
    rmse: 0.006061629544602504
    unit: m
  flight_time:
    rmse: 0.0017278956738269325
    unit: s
  drift:
    rmse: 6.16042315712419e-06
    unit: m
final: normalised RMSE 0.00664 (range 6.06 mm, flight_time 0.00173 s, drift 0.01 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00296
  (NLPD -0.973), exact_gp/matern52 4.16e-06 (NLPD -5.12), exact_gp/rbf 1.22e-06 (NLPD
  -5.58))'
ended_by: n_iter
