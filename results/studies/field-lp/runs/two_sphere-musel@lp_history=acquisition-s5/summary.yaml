experiences: 3001
completed: true
final_rmse: 0.023651293694880584
evaluations: 30
