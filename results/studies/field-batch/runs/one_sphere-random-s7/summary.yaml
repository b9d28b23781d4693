experiences: 3001
completed: true
final_rmse: 0.030578805246990286
evaluations: 30
