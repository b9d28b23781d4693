experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.0035188391486578414
final_nrmse: 0.0066798058991106544
final_rmse_per_effect:
  range:
    rmse: 0.005809275796471104
    unit: m
  flight_time:
    rmse: 0.0018436308764209711
    unit: s
  drift:
    rmse: 5.174400774345302e-06
    unit: m
final: normalised RMSE 0.00668 (range 5.81 mm, flight_time 0.00184 s, drift 0.01 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00517
  (NLPD -0.963), exact_gp/matern52 2.94e-06 (NLPD -5.05), exact_gp/rbf 9.52e-07 (NLPD
  -5.64))'
