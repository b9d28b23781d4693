experiences: 3001
completed: true
final_rmse: 0.030873977389459073
evaluations: 30
