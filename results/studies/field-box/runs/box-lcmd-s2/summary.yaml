experiences: 1001
completed: true
final_rmse: 0.018504822895897388
evaluations: 20
