experiences: 3001
completed: true
final_rmse: 0.026297266830819403
evaluations: 30
