experiences: 3001
completed: true
final_rmse: 0.027176246054881864
evaluations: 30
