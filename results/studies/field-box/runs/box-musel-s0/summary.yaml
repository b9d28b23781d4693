experiences: 1001
completed: true
final_rmse: 0.01698625271030935
evaluations: 20
