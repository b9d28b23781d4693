experiences: 3001
completed: true
final_rmse: 0.03081959892416917
evaluations: 30
