experiences: 3001
completed: true
final_rmse: 0.027668436618392047
evaluations: 30
