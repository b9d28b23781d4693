experiences: 3001
completed: true
final_rmse: 0.03021817571118481
evaluations: 30
