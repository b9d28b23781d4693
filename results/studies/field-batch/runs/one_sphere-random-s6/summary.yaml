experiences: 3001
completed: true
final_rmse: 0.033897644212203135
evaluations: 30
