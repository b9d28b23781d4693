experiences: 3001
completed: true
final_rmse: 0.021679604095576763
evaluations: 30
