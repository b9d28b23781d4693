experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0017055398046418567
final_nrmse: 0.00337098714689608
final_rmse_per_effect:
  range:
    rmse: 0.002792044035369994
    unit: m
  flight_time:
    rmse: 0.0009649190676760422
    unit: s
  drift:
    rmse: 4.401481954093545e-06
    unit: m
final: normalised RMSE 0.00337 (range 2.79 mm, flight_time 0.000965 s, drift 0.00
  mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00508
  (NLPD -0.914), exact_gp/matern52 8e-06 (NLPD -4.64), exact_gp/rbf 2.41e-06 (NLPD
  -5.22))'
ended_by: n_iter
