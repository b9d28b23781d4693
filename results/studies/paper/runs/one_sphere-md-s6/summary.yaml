experiences: 3001
completed: true
final_rmse: 0.02549006354555495
evaluations: 30
