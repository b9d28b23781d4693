experiences: 3001
completed: true
final_rmse: 0.022176475746674626
evaluations: 30
