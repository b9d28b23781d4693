experiences: 3001
completed: true
final_rmse: 0.030893876603224357
evaluations: 30
