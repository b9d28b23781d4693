experiences: 301
failed_executions: 0
completed: true
final_rmse: 0.0005702950571594044
final_nrmse: 0.000480431178489956
final_rmse_per_effect:
  x:
    rmse: 4.128346738359884e-06
    unit: m
  y:
    rmse: 6.639409382004896e-06
    unit: m
  phi:
    rmse: 0.0009877490732253867
    unit: rad
final: normalised RMSE 0.00048 (x 0.00 mm, y 0.01 mm, phi 0.000988 rad)
evaluations: 6
model: exact_gp/matern52
model_choice: 'auto: exact_gp/matern52 (held-out scaled MSE over the latest 50: svdkl
  0.00187 (NLPD -1.02), exact_gp/matern52 5.19e-08 (NLPD -5.91), exact_gp/rbf 5.39e-08
  (NLPD -5.93))'
