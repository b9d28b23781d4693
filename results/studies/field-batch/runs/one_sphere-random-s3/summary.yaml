experiences: 3001
completed: true
final_rmse: 0.030395907500692758
evaluations: 30
