experiences: 1001
completed: true
final_rmse: 0.019232419939718127
evaluations: 20
