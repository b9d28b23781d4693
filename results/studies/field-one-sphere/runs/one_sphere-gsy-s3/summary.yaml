experiences: 3001
completed: true
final_rmse: 0.031012960523156403
evaluations: 30
