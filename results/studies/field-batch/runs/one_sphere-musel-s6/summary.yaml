experiences: 3001
completed: true
final_rmse: 0.026451305487905606
evaluations: 30
