experiences: 3001
completed: true
final_rmse: 0.027312029319476454
evaluations: 30
