experiences: 3001
completed: true
final_rmse: 0.030798715603859883
evaluations: 30
