experiences: 3001
completed: true
final_rmse: 0.025384511003376693
evaluations: 30
