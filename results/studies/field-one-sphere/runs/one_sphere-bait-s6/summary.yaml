experiences: 3001
completed: true
final_rmse: 0.036423695788908673
evaluations: 30
