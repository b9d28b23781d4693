experiences: 3001
completed: true
final_rmse: 0.02853898701314677
evaluations: 30
