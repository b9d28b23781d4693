experiences: 3001
completed: true
final_rmse: 0.027111894666836642
evaluations: 30
