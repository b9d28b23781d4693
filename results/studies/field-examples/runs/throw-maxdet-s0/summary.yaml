experiences: 301
failed_executions: 0
completed: true
measure: grid
final_rmse: 0.0016392284653269705
final_nrmse: 0.0035383066026856945
final_rmse_per_effect:
  range:
    rmse: 0.002620900231670658
    unit: m
  flight_time:
    rmse: 0.0010918163909051652
    unit: s
  drift:
    rmse: 5.369245211067143e-06
    unit: m
final: normalised RMSE 0.00354 (range 2.62 mm, flight_time 0.00109 s, drift 0.01 mm)
evaluations: 6
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 50: svdkl 0.00362
  (NLPD -0.959), exact_gp/matern52 8.75e-06 (NLPD -4.67), exact_gp/rbf 4.4e-06 (NLPD
  -4.96))'
ended_by: n_iter
