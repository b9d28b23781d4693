experiences: 3001
completed: true
final_rmse: 0.028786653448199463
evaluations: 30
