experiences: 3001
completed: true
final_rmse: 0.022545821950381968
evaluations: 30
