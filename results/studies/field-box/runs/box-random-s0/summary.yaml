experiences: 1001
completed: true
final_rmse: 0.01884572309402157
evaluations: 20
