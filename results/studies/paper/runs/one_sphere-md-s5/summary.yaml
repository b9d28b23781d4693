experiences: 3001
completed: true
final_rmse: 0.027779141849480316
evaluations: 30
