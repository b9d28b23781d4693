experiences: 3001
completed: true
final_rmse: 0.028097156739440736
evaluations: 30
