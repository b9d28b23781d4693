experiences: 1001
completed: true
final_rmse: 0.017479049960247024
evaluations: 20
