experiences: 3001
completed: true
final_rmse: 0.03192931431108437
evaluations: 30
