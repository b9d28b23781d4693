experiences: 3001
completed: true
final_rmse: 0.02792200264392843
evaluations: 30
