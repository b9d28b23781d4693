experiences: 3001
completed: true
final_rmse: 0.027549325021404
evaluations: 30
