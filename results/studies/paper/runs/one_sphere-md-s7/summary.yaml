experiences: 3001
completed: true
final_rmse: 0.02458036438489923
evaluations: 30
