experiences: 3001
completed: true
final_rmse: 0.02986926786902094
evaluations: 30
