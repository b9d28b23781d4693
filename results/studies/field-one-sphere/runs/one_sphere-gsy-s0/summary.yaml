experiences: 3001
completed: true
final_rmse: 0.02982305016472912
evaluations: 30
