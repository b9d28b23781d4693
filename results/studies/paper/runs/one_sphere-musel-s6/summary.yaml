experiences: 3001
completed: true
final_rmse: 0.02151534940615132
evaluations: 30
