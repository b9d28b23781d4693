experiences: 1001
completed: true
final_rmse: 0.016882273767267503
evaluations: 20
