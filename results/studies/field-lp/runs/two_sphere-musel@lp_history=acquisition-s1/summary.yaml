experiences: 3001
completed: true
final_rmse: 0.021780973842212645
evaluations: 30
