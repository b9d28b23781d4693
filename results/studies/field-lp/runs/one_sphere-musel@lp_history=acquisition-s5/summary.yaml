experiences: 3001
completed: true
final_rmse: 0.0243590914165633
evaluations: 30
