experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.0037758400361038494
final_nrmse: 0.006440499367288135
final_rmse_per_effect:
  range:
    rmse: 0.006369840906816862
    unit: m
  flight_time:
    rmse: 0.0014818870583278583
    unit: s
  drift:
    rmse: 6.442277319235846e-06
    unit: m
final: normalised RMSE 0.00644 (range 6.37 mm, flight_time 0.00148 s, drift 0.01 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00493
  (NLPD -0.962), exact_gp/matern52 2.71e-05 (NLPD -5.06), exact_gp/rbf 3.79e-06 (NLPD
  -5.48))'
