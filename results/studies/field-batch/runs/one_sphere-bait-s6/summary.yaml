experiences: 3001
completed: true
final_rmse: 0.034744020668028015
evaluations: 30
