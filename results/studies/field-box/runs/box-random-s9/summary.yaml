experiences: 1001
completed: true
final_rmse: 0.018602493489574497
evaluations: 20
