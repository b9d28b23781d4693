experiences: 3001
completed: true
final_rmse: 0.02776304410277607
evaluations: 30
