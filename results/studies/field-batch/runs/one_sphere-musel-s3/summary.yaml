experiences: 3001
completed: true
final_rmse: 0.027890652032379105
evaluations: 30
