experiences: 3001
completed: true
final_rmse: 0.02772183657967013
evaluations: 30
