experiences: 3001
completed: true
final_rmse: 0.024599344220304336
evaluations: 30
