experiences: 3001
completed: true
final_rmse: 0.027972613355596598
evaluations: 30
