experiences: 3001
completed: true
final_rmse: 0.02920181585356118
evaluations: 30
