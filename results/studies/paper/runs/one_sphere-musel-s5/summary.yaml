experiences: 3001
completed: true
final_rmse: 0.022407630241862164
evaluations: 30
