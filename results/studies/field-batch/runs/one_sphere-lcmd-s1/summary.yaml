experiences: 3001
completed: true
final_rmse: 0.02570465806032834
evaluations: 30
