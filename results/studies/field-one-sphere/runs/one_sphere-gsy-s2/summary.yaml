experiences: 3001
completed: true
final_rmse: 0.025186233772429078
evaluations: 30
