experiences: 1001
completed: true
final_rmse: 0.0188249251252181
evaluations: 20
