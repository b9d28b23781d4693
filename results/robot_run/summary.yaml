experiences: 23
failed_executions: 0
completed: true
measure: holdout
final_rmse: 0.0030474599160347027
final_nrmse: 0.27159212590127146
final_rmse_per_effect:
  dx:
    rmse: 0.0032009893411179178
    unit: m
  dy:
    rmse: 0.0028857739200647643
    unit: m
final: holdout RMSE 3.05 mm
evaluations: 22
model: exact_gp/rbf
model_choice: 'auto: exact_gp/rbf (held-out scaled MSE over the latest 19: svdkl 0.152
  (NLPD 0.631), exact_gp/matern52 0.089 (NLPD 7.83e+03), exact_gp/rbf 0.0886 (NLPD
  8.05e+03))'
ended_by: 'stopped by prequential_plateau: its mean prequential_rmse over the last
  8 evaluations improved by 2.7 % (< 10 %)'
