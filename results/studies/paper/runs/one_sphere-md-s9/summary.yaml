experiences: 3001
completed: true
final_rmse: 0.02436260143886724
evaluations: 30
