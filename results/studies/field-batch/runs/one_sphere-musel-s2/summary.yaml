experiences: 3001
completed: true
final_rmse: 0.026152211452605836
evaluations: 30
