experiences: 1001
completed: true
final_rmse: 0.017145646150251655
evaluations: 20
