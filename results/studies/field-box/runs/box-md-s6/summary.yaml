experiences: 1001
completed: true
final_rmse: 0.01633847575014774
evaluations: 20
