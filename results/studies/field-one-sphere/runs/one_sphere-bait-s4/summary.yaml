experiences: 3001
completed: true
final_rmse: 0.03243495407391106
evaluations: 30
