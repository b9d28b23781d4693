experiences: 1001
completed: true
final_rmse: 0.01849848977689351
evaluations: 20
