experiences: 3001
completed: true
final_rmse: 0.03168050173035191
evaluations: 30
