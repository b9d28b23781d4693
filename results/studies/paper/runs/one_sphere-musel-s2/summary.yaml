experiences: 3001
completed: true
final_rmse: 0.024888917026833497
evaluations: 30
