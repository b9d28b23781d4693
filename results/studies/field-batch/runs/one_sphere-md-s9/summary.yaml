experiences: 3001
completed: true
final_rmse: 0.02823376042435676
evaluations: 30
