experiences: 3001
completed: true
final_rmse: 0.027620809013298348
evaluations: 30
