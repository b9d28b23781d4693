experiences: 3001
completed: true
final_rmse: 0.0245026633124282
evaluations: 30
