experiences: 3001
completed: true
final_rmse: 0.02525168593317994
evaluations: 30
