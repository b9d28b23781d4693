experiences: 3001
completed: true
final_rmse: 0.027247919267692215
evaluations: 30
