experiences: 3001
completed: true
final_rmse: 0.03132560096290907
evaluations: 30
