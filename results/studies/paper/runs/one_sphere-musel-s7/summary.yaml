experiences: 3001
completed: true
final_rmse: 0.023325354681590162
evaluations: 30
