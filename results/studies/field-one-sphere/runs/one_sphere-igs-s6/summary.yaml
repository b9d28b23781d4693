experiences: 3001
completed: true
final_rmse: 0.02146693037909096
evaluations: 30
