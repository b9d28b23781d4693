experiences: 1001
completed: true
final_rmse: 0.016582966954695803
evaluations: 20
