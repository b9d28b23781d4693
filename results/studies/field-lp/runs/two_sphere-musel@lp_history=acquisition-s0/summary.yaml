experiences: 3001
completed: true
final_rmse: 0.023282412415840274
evaluations: 30
