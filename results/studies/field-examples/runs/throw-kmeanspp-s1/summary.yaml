experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.002448748486989371
final_nrmse: 0.006323495232565973
final_rmse_per_effect:
  range:
    rmse: 0.0036380155001061237
    unit: m
  flight_time:
    rmse: 0.002180344245427766
    unit: s
  drift:
    rmse: 7.046276734074718e-06
    unit: m
final: normalised RMSE 0.00632 (range 3.64 mm, flight_time 0.00218 s, drift 0.01 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00726
  (NLPD -0.916), exact_gp/matern52 3.66e-06 (NLPD -5.04), exact_gp/rbf 1.16e-06 (NLPD
  -5.56))'
ended_by: n_iter
