experiences: 1001
completed: true
final_rmse: 0.016764189471220006
evaluations: 20
