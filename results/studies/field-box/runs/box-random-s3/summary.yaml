experiences: 1001
completed: true
final_rmse: 0.018587399535215997
evaluations: 20
