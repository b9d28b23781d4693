experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0028290235057349586
final_nrmse: 0.005771247616814362
final_rmse_per_effect:
  range:
    rmse: 0.004587475059701904
    unit: m
  flight_time:
    rmse: 0.0017219689839692968
    unit: s
  drift:
    rmse: 4.16927613905749e-06
    unit: m
final: normalised RMSE 0.00577 (range 4.59 mm, flight_time 0.00172 s, drift 0.00 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00464
  (NLPD -0.929), exact_gp/matern52 4.13e-06 (NLPD -4.78), exact_gp/rbf 1.71e-06 (NLPD
  -5.32))'
ended_by: n_iter
