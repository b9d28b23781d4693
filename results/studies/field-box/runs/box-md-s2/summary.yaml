experiences: 1001
completed: true
final_rmse: 0.016268874810507712
evaluations: 20
