experiences: 3001
completed: true
final_rmse: 0.024735070935306212
evaluations: 30
