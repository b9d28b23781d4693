experiences: 3001
completed: true
final_rmse: 0.0314388150038151
evaluations: 30
