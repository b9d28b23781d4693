experiences: 3001
completed: true
final_rmse: 0.0301906885358047
evaluations: 30
