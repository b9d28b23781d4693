experiences: 3001
completed: true
final_rmse: 0.027620238079207833
evaluations: 30
