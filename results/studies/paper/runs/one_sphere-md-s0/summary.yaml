experiences: 3001
completed: true
final_rmse: 0.023335064646481614
evaluations: 30
