experiences: 3001
completed: true
final_rmse: 0.03563703365664293
evaluations: 30
