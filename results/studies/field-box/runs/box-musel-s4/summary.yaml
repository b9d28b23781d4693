experiences: 1001
completed: true
final_rmse: 0.01836812767520586
evaluations: 20
