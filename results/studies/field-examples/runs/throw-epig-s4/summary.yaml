experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0019649137511126946
final_nrmse: 0.004557069943083088
final_rmse_per_effect:
  range:
    rmse: 0.0030604029620761057
    unit: m
  flight_time:
    rmse: 0.0014888143742657204
    unit: s
  drift:
    rmse: 4.859694521366696e-06
    unit: m
final: normalised RMSE 0.00456 (range 3.06 mm, flight_time 0.00149 s, drift 0.00 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00386
  (NLPD -0.958), exact_gp/matern52 1.39e-06 (NLPD -4.99), exact_gp/rbf 4.28e-07 (NLPD
  -5.6))'
ended_by: n_iter
