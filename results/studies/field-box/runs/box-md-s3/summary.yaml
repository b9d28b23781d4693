experiences: 1001
completed: true
final_rmse: 0.01650520192578618
evaluations: 20
