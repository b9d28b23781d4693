experiences: 3001
completed: true
final_rmse: 0.029795130827265173
evaluations: 30
