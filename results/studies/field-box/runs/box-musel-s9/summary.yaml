experiences: 1001
completed: true
final_rmse: 0.018870943440559788
evaluations: 20
