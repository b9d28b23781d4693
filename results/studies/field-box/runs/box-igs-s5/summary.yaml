experiences: 1001
completed: true
final_rmse: 0.017697818859782503
evaluations: 20
