experiences: 1001
completed: true
final_rmse: 0.016628523719077436
evaluations: 20
