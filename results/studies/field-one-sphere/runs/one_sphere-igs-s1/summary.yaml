experiences: 3001
completed: true
final_rmse: 0.022189701152315753
evaluations: 30
