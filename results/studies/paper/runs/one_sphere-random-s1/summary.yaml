experiences: 3001
completed: true
final_rmse: 0.03021058837245927
evaluations: 30
