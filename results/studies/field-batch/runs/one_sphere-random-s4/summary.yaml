experiences: 3001
completed: true
final_rmse: 0.03293729630018794
evaluations: 30
