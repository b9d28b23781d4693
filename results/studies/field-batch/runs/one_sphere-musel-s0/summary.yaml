experiences: 3001
completed: true
final_rmse: 0.025684774051482222
evaluations: 30
