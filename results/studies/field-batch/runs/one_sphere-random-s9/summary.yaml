experiences: 3001
completed: true
final_rmse: 0.03055181785270595
evaluations: 30
